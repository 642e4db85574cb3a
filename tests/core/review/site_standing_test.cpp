// A site's visit in the report's summary: where the visit stands in the site's register
// (new, still open, not seen, not covered, resolved since the visit before), in the Markdown,
// HTML and JSON exports.
#include <gtest/gtest.h>

#include <cstdlib>
#include <ctime>
#include <nlohmann/json.hpp>

#include "core/review/json_export.hpp"
#include "core/review/report_exporters.hpp"
#include "core/review/site_standing.hpp"
#include "core/store/hazard_register.hpp"
#include "core/store/site_store.hpp"
#include "review_fixture.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;
using namespace sitewalk::core::review::test;

namespace {

SiteVisit visitOf(Id site, const std::string& uuid, std::int64_t t) {
    SiteVisit v;
    v.site_id = site;
    v.inspection_uuid = uuid;
    v.inspection_dir = "/tmp/" + uuid;
    v.started_at = {t};
    v.frame_is_site = true;
    return v;
}

VisitFinding finding(Id id, const std::string& category, double x, double y) {
    return {id, category, "", "Finding " + std::to_string(id), {x, y, 0}};
}

const auto kAllCovered = [](const Eigen::Vector3d&) { return true; };

}  // namespace

TEST(SiteStanding, a_visit_says_what_is_new_still_open_and_resolved_since_the_visit_before) {
    ::setenv("TZ", "UTC", 1);
    ::tzset();
    TempDir dir("standing");
    auto sites = SiteStore::open(dir.path() / "sites");
    const SiteRecord site = sites->createSite("Tower 3");
    // Visit 1 on 14 Dec 2026: a cord, a ladder and scrap.
    constexpr std::int64_t kDec14 = 1'797'206'400LL * 1'000'000'000LL;  // 2026-12-14 00:00 UTC
    const Id v1 = sites->addVisit(visitOf(site.id, "u1", kDec14));
    auto m1 = matchToRegister({}, {finding(1, "electrical", 9, 7), finding(2, "falls", 8, 14), finding(3, "housekeeping", 2, 2)},
                              kAllCovered);
    sites->applyRegister(v1, m1.created, m1.updates);
    const auto entries = sites->registerEntries(site.id);
    // Between the visits the inspector resolves the scrap (decided now, after 14 Dec).
    sites->decide(entries[2].id, RegisterDecision::Resolved, "ana");
    // Visit 2: the cord still there, the ladder gone, a new hole; the resolved scrap takes no part.
    const Id v2 = sites->addVisit(visitOf(site.id, "u2", kDec14 + 86'400'000'000'000LL));
    auto m2 = matchToRegister(sites->registerEntries(site.id), {finding(7, "electrical", 9.5, 7), finding(8, "falls", 15, 3)},
                              [](const Eigen::Vector3d& p) { return p.x() > 5; });
    sites->applyRegister(v2, m2.created, m2.updates);

    const auto first = siteStanding(*sites, "u1");
    ASSERT_TRUE(first);
    EXPECT_EQ(first->visit_number, 1);
    EXPECT_EQ(first->created, 3);
    EXPECT_FALSE(first->since);
    EXPECT_EQ(siteStandingLine(*first), "Site register (Tower 3, visit 1 of 2): 3 new, 0 still open, 0 not seen where they were, 0 not covered.");
    const auto second = siteStanding(*sites, "u2");
    ASSERT_TRUE(second);
    EXPECT_EQ(second->visit_number, 2);
    EXPECT_EQ(second->created, 1);
    EXPECT_EQ(second->still_open, 1);
    EXPECT_EQ(second->not_seen, 1);
    EXPECT_EQ(second->resolved_since, 1);
    const std::string line = siteStandingLine(*second);
    EXPECT_EQ(line, "Site register (Tower 3, visit 2 of 2): 1 new, 1 still open, 1 not seen where they were, "
                    "0 not covered, 1 resolved since 14 Dec.");
    EXPECT_FALSE(siteStanding(*sites, "not a visit"));

    // In the exports' summaries.
    auto sample = makeReportSample(dir / "insp");
    auto snap = loadSnapshot(*sample.store);
    EXPECT_EQ(exportMarkdown(snap).find("Site register"), std::string::npos) << "no site, no line";
    snap.site = second;
    const std::string md = exportMarkdown(snap);
    const auto at = md.find("Site register (Tower 3, visit 2 of 2): 1 new, 1 still open");
    ASSERT_NE(at, std::string::npos) << md.substr(0, 1500);
    EXPECT_LT(at, md.find("## Summary by category")) << "in the summary";
    EXPECT_NE(exportHtml(snap).find("1 resolved since 14 Dec."), std::string::npos);
    const auto j = nlohmann::json::parse(exportJson(snap, {false}));
    EXPECT_EQ(j["site_register"]["new"], 1);
    EXPECT_EQ(j["site_register"]["still_open"], 1);
    EXPECT_EQ(j["site_register"]["resolved_since"], 1);
    EXPECT_EQ(j["site_register"]["summary"], line);
}
