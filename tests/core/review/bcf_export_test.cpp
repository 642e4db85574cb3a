// The BCF 2.1 export (issue 24, part 3): every topic passes the rules of buildingSMART's
// BCF 2.1 schemas (bcf_checker.hpp), and what a BIM tool reads back is the findings'
// titles, statuses, priorities, dates, people, comments, snapshots and viewpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <set>

#include "bcf_checker.hpp"
#include "core/review/bcf_export.hpp"
#include "core/review/exporter.hpp"
#include "core/review/name_uuid.hpp"
#include "core/review/record_json.hpp"
#include "core/review/xml_writer.hpp"
#include "core/review/zip_writer.hpp"
#include "review_fixture.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;
using namespace sitewalk::core::review::test;

namespace {

std::vector<ZipEntry> unzip(const TempDir& dir, const std::string& bytes) {
    const auto file = dir / "out.bcfzip";
    std::filesystem::create_directories(dir.path());
    {
        std::ofstream out(file, std::ios::binary);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    std::string error;
    auto entries = readZip(file, &error);
    EXPECT_EQ(error, "");
    return entries;
}

const ZipEntry* entry(const std::vector<ZipEntry>& entries, const std::string& name) {
    for (const auto& e : entries)
        if (e.name == name) return &e;
    return nullptr;
}

XmlNode xml(const ZipEntry* e) {
    EXPECT_NE(e, nullptr);
    if (!e) return {};
    std::string error;
    auto root = parseXml(e->bytes, &error);
    EXPECT_TRUE(root) << error;
    return root ? *root : XmlNode{};
}

std::string join(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += s + "\n";
    return out;
}

Eigen::Vector3d pointOf(const XmlNode& n) {
    return {std::stod(n.childText("X")), std::stod(n.childText("Y")), std::stod(n.childText("Z"))};
}

// The camera the sample frames are taken with: 0.3 m ahead of the base, 0.1 m up, tilted
// 15 degrees down.
CameraModel sampleCamera() {
    CameraModel c;
    c.width = 160;
    c.height = 120;
    c.hfov_deg = 100;
    c.base_T_camera = Pose3::Identity();
    c.base_T_camera.translation() = Eigen::Vector3d(0.3, 0.0, 0.1);
    c.base_T_camera.linear() = Eigen::AngleAxisd(15 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return c;
}

// The sample as an inspector leaves it: the ladder confirmed and then resolved with notes,
// a person and a date; the boxes B3 drew; the camera the inspection records.
struct Reviewed {
    TempDir dir{"bcf"};
    Sample sample;
    InspectionSnapshot snap;

    Reviewed() : sample(makeSample(dir / "insp")) {
        auto& st = *sample.store;
        auto ladder = *st.finding(sample.findings[0]);
        ladder.status = FindingStatus::Confirmed;
        ladder.notes = "Spoke to the foreman; the ladder is tagged out.";
        ladder.responsible = "Luis Ortega";
        ladder.due_date = "2026-12-31";
        ladder.corrective_action = "Replace with a ladder that reaches 3 ft above the landing.";
        st.updateFinding(ladder, "Ana Ruiz");
        ladder.status = FindingStatus::Resolved;
        st.updateFinding(ladder, "Marta Gil");
        auto house = *st.finding(sample.findings[2]);
        house.status = FindingStatus::FalseAlarm;
        st.updateFinding(house, "Ana Ruiz");
        st.setSettings(Json{{"camera", toJson(sampleCamera())}}.dump());
        snap = loadSnapshot(st);
        // B3's boxes: frame 1 red; frame 2 (same ladder) red and more severe, so it is the best photo.
        snap.frames.at(1).assessment->box = ImageBox{0.1, 0.1, 0.5, 0.5};
        auto& a2 = *snap.frames.at(2).assessment;
        a2.label = SafetyLabel::Unsafe;
        a2.severity = 5;
        a2.category = HazardCategory::Falls;
        a2.box = ImageBox{0.25, 0.3, 0.75, 0.9};
        snap.frames.at(3).assessment->box = ImageBox{0.0, 0.0, 0.4, 0.6};
    }
};

}  // namespace

TEST(NameUuid, sha1_and_version_5_uuids_match_the_published_values) {
    EXPECT_EQ(hexText(sha1("")), "da39a3ee5e6b4b0d3255bfef95601890afd80709");
    EXPECT_EQ(hexText(sha1("abc")), "a9993e364706816aba3e25717850c26c9cd0d89d");
    EXPECT_EQ(hexText(sha1("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
              "84983e441c3bd26ebaae4aa1f95129e5e54670f1");
    EXPECT_EQ(hexText(sha1(std::string(55, 'x'))), "cef734ba81a024479e09eb5a75b6ddae62e6abf1");  // one block of padding
    EXPECT_EQ(hexText(sha1(std::string(64, 'x'))), "bb2fa3ee7afb9f54c6dfb5d021f14b1ffe40c163");  // a block of its own
    EXPECT_EQ(hexText(sha1(std::string(1000000, 'a'))), "34aa973cd4c4daa4f61eeb2bdbad27316534016f");
    // Python's uuid.uuid5(uuid.NAMESPACE_DNS, "python.org"), the documentation's example.
    EXPECT_EQ(uuidV5("6ba7b810-9dad-11d1-80b4-00c04fd430c8", "python.org"), "886313e1-3b8a-5372-9b90-0c9aee199e5d");
    EXPECT_EQ(uuidV5(kUrlNamespace, "urn:sitewalk:inspection:abc:finding:1"), "aee49bfa-99b0-553a-89f4-58e3378d1f79");
    EXPECT_EQ(bcfTopicGuid("ABC", 1), "aee49bfa-99b0-553a-89f4-58e3378d1f79") << "the inspection uuid's case does not matter";
    EXPECT_NE(bcfTopicGuid("abc", 1), bcfTopicGuid("abc", 2));
    EXPECT_NE(bcfTopicGuid("abc", 1), bcfTopicGuid("abd", 1));
    EXPECT_FALSE(parseUuid("not-a-uuid"));
    EXPECT_FALSE(parseUuid("6ba7b810x9dad-11d1-80b4-00c04fd430c8"));
}

TEST(XmlWriter, keeps_any_text_as_text_in_well_formed_xml) {
    const std::string hostile = std::string("a ]]> <b>&amp; \"q\" 'a' \x01\x02\x0b\x1f") + "\xff\xfe" +
                                "\xed\xa0\x80" /* a surrogate */ + "\xef\xbf\xbe" /* U+FFFE */ + "\xc0\xaf" /* overlong / */ +
                                "\r\n\ttab \xe2\x80\xae" /* RLO */ + " \xc3\xb1 \xf0\x9f\x91\xb7 end";
    XmlWriter w;
    w.start("Root", {{"Attr", hostile}});
    w.element("Text", hostile);
    w.end();
    const std::string doc = w.finish();
    for (unsigned char c : doc) EXPECT_FALSE(c < 0x20 && c != '\t' && c != '\n' && c != '\r') << int(c);
    EXPECT_EQ(doc.find("]]>"), std::string::npos);
    std::string error;
    const auto root = parseXml(doc, &error);
    ASSERT_TRUE(root) << error << "\n" << doc;
    const std::string expected = xmlCleanText(hostile);
    EXPECT_EQ(root->childText("Text"), expected);
    EXPECT_EQ(root->attributes.at("Attr"), expected) << "tab, CR and LF survive in attributes";
    EXPECT_NE(expected.find("a ]]> <b>&amp; \"q\" 'a' "), std::string::npos);
    EXPECT_NE(expected.find("\r\n\ttab "), std::string::npos);
    EXPECT_NE(expected.find(" \xc3\xb1 \xf0\x9f\x91\xb7 end"), std::string::npos) << "real letters stay";
    EXPECT_EQ(expected.find('\x01'), std::string::npos);
    EXPECT_EQ(expected.find("\xed\xa0\x80"), std::string::npos);
    EXPECT_EQ(expected.find("\xef\xbf\xbe"), std::string::npos);
    EXPECT_EQ(expected.find("\xe2\x80\xae"), std::string::npos) << "the bidi override is replaced as in every export";
}

TEST(ZipWriter, refuses_names_that_leave_the_folder) {
    for (const char* bad : {"", "/etc/passwd", "../x", "a/../../x", "a/./b", "a//b", "a\\b", "C:x", "..", ".", "/", "a\nb"})
        EXPECT_FALSE(safeZipEntryName(bad)) << bad;
    for (const char* ok : {"bcf.version", "a/b.png", "a/", "aee49bfa-99b0-553a-89f4-58e3378d1f79/markup.bcf", "a..b"})
        EXPECT_TRUE(safeZipEntryName(ok)) << ok;
    ZipWriter z(Timestamp::fromSeconds(1.7e9));
    EXPECT_THROW(z.addFile("../evil", "x"), ZipError);
    EXPECT_THROW(z.addFolder("/abs"), ZipError);
}

TEST(ZipWriter, writes_an_archive_another_reader_reads_back) {
    TempDir dir("zip");
    ZipWriter z(Timestamp::fromSeconds(1.7e9));
    const std::string text(100000, 'x'), noise = [] {
        std::string s;
        for (int i = 0; i < 5000; ++i) s += static_cast<char>((i * 7919) % 251);
        return s;
    }();
    z.addFile("bcf.version", "<Version/>");
    z.addFolder("topic");
    z.addFile("topic/a.txt", text);
    z.addFile("topic/b.bin", noise, false);
    z.addFile("topic/empty", "");
    EXPECT_THROW(z.addFile("topic/a.txt", "again"), ZipError);
    const std::string bytes = z.finish();
    EXPECT_LT(bytes.size(), 20000u) << "the text is deflated";
    const auto entries = unzip(dir, bytes);
    ASSERT_EQ(entries.size(), 5u);
    EXPECT_EQ(entries[0].name, "bcf.version");
    EXPECT_EQ(entries[1].name, "topic/");
    EXPECT_EQ(entries[2].bytes, text);
    EXPECT_EQ(entries[3].bytes, noise);
    EXPECT_EQ(entries[4].bytes, "");
}

TEST(BcfExport, maps_status_severity_dates_and_citations_as_documented) {
    EXPECT_STREQ(bcfTopicStatus(FindingStatus::Open), "Open");
    EXPECT_STREQ(bcfTopicStatus(FindingStatus::Confirmed), "Open");
    EXPECT_STREQ(bcfTopicStatus(FindingStatus::Resolved), "Closed");
    EXPECT_STREQ(bcfTopicStatus(FindingStatus::FalseAlarm), "Closed");
    EXPECT_EQ(bcfPriority(1), "Low");
    EXPECT_EQ(bcfPriority(2), "Low");
    EXPECT_EQ(bcfPriority(3), "Medium");
    EXPECT_EQ(bcfPriority(4), "High");
    EXPECT_EQ(bcfPriority(5), "Critical");
    EXPECT_FALSE(bcfPriority(0));
    EXPECT_FALSE(bcfPriority(6));
    EXPECT_EQ(bcfDueDate("2026-12-31"), "2026-12-31T12:00:00Z");
    EXPECT_EQ(bcfDueDate("2028-02-29"), "2028-02-29T12:00:00Z");
    for (const char* bad : {"", "2027-02-29", "2026-13-01", "2026-00-10", "2026-1-5", "next friday", "2026-12-31T00:00"})
        EXPECT_FALSE(bcfDueDate(bad)) << bad;
    EXPECT_EQ(bcfDateTime(Timestamp::fromSeconds(1.7e9)), "2023-11-14T22:13:20Z");
    EXPECT_EQ(parseExportFormat("bcf"), ExportFormat::Bcf);
    EXPECT_EQ(parseExportFormat("bcfzip"), ExportFormat::Bcf);
    EXPECT_STREQ(formatExtension(ExportFormat::Bcf), ".bcfzip");
}

TEST(BcfExport, every_topic_passes_the_bcf_2_1_schema_rules) {
    Reviewed r;
    const auto entries = unzip(r.dir, renderExport(r.snap, ExportFormat::Bcf));
    std::vector<std::string> topics;
    EXPECT_EQ(join(archiveProblems(entries, &topics)), "");
    ASSERT_EQ(topics.size(), 3u) << "one topic per finding";
    for (Id id : r.sample.findings)
        EXPECT_NE(std::find(topics.begin(), topics.end(), bcfTopicGuid(r.snap.info.uuid, id)), topics.end());
    // The checker finds what it is there to find.
    auto broken = entries;
    for (auto& e : broken)
        if (e.name.ends_with("markup.bcf")) {
            const auto title = e.bytes.find("<Title>");
            ASSERT_NE(title, std::string::npos);
            e.bytes.insert(title, "<Index>x</Index>");  // before Title: out of order, and not an int
            break;
        }
    const auto problems = join(archiveProblems(broken));
    EXPECT_NE(problems.find("Markup/Topic/Index = 'x' is not a xs:int"), std::string::npos) << problems;
    EXPECT_NE(problems.find("Markup/Topic lacks <Title> (or it is out of order)"), std::string::npos) << problems;
}

TEST(BcfExport, a_round_trip_keeps_what_a_bim_tool_shows) {
    Reviewed r;
    const auto entries = unzip(r.dir, renderExport(r.snap, ExportFormat::Bcf));
    const std::string ladder = bcfTopicGuid(r.snap.info.uuid, r.sample.findings[0]);
    const std::string ppe = bcfTopicGuid(r.snap.info.uuid, r.sample.findings[1]);
    const std::string house = bcfTopicGuid(r.snap.info.uuid, r.sample.findings[2]);

    const XmlNode m = xml(entry(entries, ladder + "/markup.bcf"));
    const XmlNode* t = m.child("Topic");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->childText("Title"), "Ladder side rails too short (B1)");
    EXPECT_EQ(t->attributes.at("TopicStatus"), "Closed");
    EXPECT_EQ(t->childText("Priority"), "High");
    EXPECT_EQ(t->childText("DueDate"), "2026-12-31T12:00:00Z");
    EXPECT_EQ(t->childText("AssignedTo"), "Luis Ortega");
    EXPECT_EQ(t->childText("CreationDate"), bcfDateTime(r.snap.report->created_at)) << "made with the report";
    EXPECT_EQ(t->childText("CreationAuthor"), "Ana Ruiz") << "the inspection's inspector";
    EXPECT_EQ(t->childText("ModifiedAuthor"), "Marta Gil") << "the last edit";
    std::set<std::string> labels;
    for (const auto* l : t->all("Labels")) labels.insert(l->text);
    EXPECT_EQ(labels, (std::set<std::string>{"Falls", "29 CFR 1926.1053(b)(1)", "Resolved"}));
    const std::string description = t->childText("Description");
    EXPECT_NE(description.find("The extension ladder does not reach 3 ft above the landing."), std::string::npos);
    EXPECT_NE(description.find("Corrective action: Replace with a ladder"), std::string::npos);
    EXPECT_NE(description.find("Seen in frames 1, 2"), std::string::npos) << description;

    // Comments: the notes, then each status change, in time order, each at the viewpoint.
    const auto comments = m.all("Comment");
    ASSERT_EQ(comments.size(), 3u);
    EXPECT_EQ(comments[0]->childText("Comment"), "Spoke to the foreman; the ladder is tagged out.");
    EXPECT_EQ(comments[0]->childText("Author"), "Ana Ruiz");
    EXPECT_EQ(comments[1]->childText("Comment"), "Status changed from Open to Confirmed.");
    EXPECT_EQ(comments[2]->childText("Comment"), "Status changed from Confirmed to Resolved.");
    EXPECT_EQ(comments[2]->childText("Author"), "Marta Gil");
    const auto viewpoints = m.all("Viewpoints");
    ASSERT_EQ(viewpoints.size(), 1u);
    for (const auto* c : comments) EXPECT_EQ(c->child("Viewpoint")->attributes.at("Guid"), viewpoints[0]->attributes.at("Guid"));
    EXPECT_EQ(viewpoints[0]->childText("Snapshot"), "snapshot.png");

    // The viewpoint: frame 2's camera (its box is the most severe), in the site frame.
    const XmlNode v = xml(entry(entries, ladder + "/viewpoint.bcfv"));
    const XmlNode* cam = v.child("PerspectiveCamera");
    ASSERT_NE(cam, nullptr);
    const Pose3 world_T_camera = *r.snap.frames.at(2).frame.pose * sampleCamera().base_T_camera;
    EXPECT_LT((pointOf(*cam->child("CameraViewPoint")) - world_T_camera.translation()).norm(), 1e-5);
    EXPECT_LT((pointOf(*cam->child("CameraDirection")) - world_T_camera.linear() * Eigen::Vector3d::UnitX()).norm(), 1e-5);
    EXPECT_LT((pointOf(*cam->child("CameraUpVector")) - world_T_camera.linear() * Eigen::Vector3d::UnitZ()).norm(), 1e-5);
    EXPECT_LT(pointOf(*cam->child("CameraDirection")).z(), -0.2) << "looking 15 degrees down";
    EXPECT_EQ(cam->childText("FieldOfView"), "60.000000") << "100 degrees, narrowed to what visinfo.xsd allows";

    // The snapshot: frame 2's photo with its red box where B3 put it.
    const auto* png = entry(entries, ladder + "/snapshot.png");
    ASSERT_NE(png, nullptr);
    const cv::Mat img = cv::imdecode(cv::Mat(1, static_cast<int>(png->bytes.size()), CV_8U, const_cast<char*>(png->bytes.data())),
                                     cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(img.cols, 160);
    EXPECT_EQ(img.rows, 120);
    const auto red = boxColour(BoxTone::Unsafe);
    const auto isRed = [&](int x, int y) {
        const auto p = img.at<cv::Vec3b>(y, x);
        return p[2] == red.r && p[1] == red.g && p[0] == red.b;
    };
    // Box 0.25..0.75 x 0.3..0.9 of 160 x 120: columns 40..119, rows 36..107.
    for (int y = 60; y < 100; y += 5) {
        EXPECT_TRUE(isRed(40, y)) << y;
        EXPECT_TRUE(isRed(119, y)) << y;
        EXPECT_FALSE(isRed(80, y)) << "inside the box is the photo";
        EXPECT_FALSE(isRed(10, y)) << "outside too";
    }
    for (int x = 50; x < 110; x += 10) EXPECT_TRUE(isRed(x, 107)) << x;
    // Same pixels as the frame elsewhere: the photo itself is not altered.
    const auto jpeg = r.snap.readImage(r.snap.frames.at(2).frame);
    const cv::Mat original = cv::imdecode(cv::Mat(1, static_cast<int>(jpeg.size()), CV_8U, const_cast<std::uint8_t*>(jpeg.data())),
                                          cv::IMREAD_COLOR);
    EXPECT_EQ(original.at<cv::Vec3b>(115, 5), img.at<cv::Vec3b>(115, 5));

    // The PPE finding: open, medium, no due date, frame 3's box.
    const XmlNode pm = xml(entry(entries, ppe + "/markup.bcf"));
    EXPECT_EQ(pm.child("Topic")->attributes.at("TopicStatus"), "Open");
    EXPECT_EQ(pm.child("Topic")->childText("Priority"), "Medium");
    EXPECT_EQ(pm.child("Topic")->child("DueDate"), nullptr);
    EXPECT_EQ(pm.child("Topic")->child("ModifiedDate"), nullptr) << "never edited";
    EXPECT_TRUE(pm.all("Comment").empty());
    // The false alarm is closed and says so.
    const XmlNode hm = xml(entry(entries, house + "/markup.bcf"));
    EXPECT_EQ(hm.child("Topic")->attributes.at("TopicStatus"), "Closed");
    std::set<std::string> house_labels;
    for (const auto* l : hm.child("Topic")->all("Labels")) house_labels.insert(l->text);
    EXPECT_TRUE(house_labels.count("False alarm"));
    EXPECT_EQ(hm.child("Topic")->childText("Priority"), "Low");
}

TEST(BcfExport, a_re_export_keeps_the_topics_and_gives_the_same_bytes) {
    Reviewed r;
    const std::string first = renderExport(r.snap, ExportFormat::Bcf);
    EXPECT_EQ(renderExport(r.snap, ExportFormat::Bcf), first) << "no clock, no randomness in the archive";
    // The inspector edits the ladder's title: the same topic, modified.
    auto& st = *r.sample.store;
    auto ladder = *st.finding(r.sample.findings[0]);
    ladder.title = "Ladder too short at the north landing";
    st.updateFinding(ladder, "Ana Ruiz");
    auto again = loadSnapshot(st);
    const auto entries = unzip(r.dir, renderExport(again, ExportFormat::Bcf));
    std::vector<std::string> topics;
    EXPECT_EQ(join(archiveProblems(entries, &topics)), "");
    const std::string guid = bcfTopicGuid(again.info.uuid, r.sample.findings[0]);
    EXPECT_NE(std::find(topics.begin(), topics.end(), guid), topics.end());
    const XmlNode m = xml(entry(entries, guid + "/markup.bcf"));
    EXPECT_EQ(m.child("Topic")->childText("Title"), "Ladder too short at the north landing");
    // Another inspection of the same site: other topics.
    TempDir other("bcf-other");
    auto s2 = makeSample(other / "insp");
    EXPECT_NE(bcfTopicGuid(s2.store->info().uuid, s2.findings[0]), guid);
}

TEST(BcfExport, a_topic_goes_without_the_viewpoint_or_snapshot_it_cannot_have) {
    TempDir dir("bcf-bare");
    auto s = makeSample(dir / "insp");
    auto snap = loadSnapshot(*s.store);  // no camera in the settings, no boxes
    snap.frames.at(5).frame.image_path = "../../etc/passwd";  // the housekeeping finding's only frame
    const auto entries = unzip(dir, exportBcf(snap));
    EXPECT_EQ(join(archiveProblems(entries)), "");
    const std::string ladder = bcfTopicGuid(snap.info.uuid, s.findings[0]);
    const std::string house = bcfTopicGuid(snap.info.uuid, s.findings[2]);
    EXPECT_EQ(entry(entries, ladder + "/viewpoint.bcfv"), nullptr) << "the camera's mount is not known";
    ASSERT_NE(entry(entries, ladder + "/snapshot.png"), nullptr) << "the photo still is, without a box";
    const XmlNode m = xml(entry(entries, ladder + "/markup.bcf"));
    ASSERT_EQ(m.all("Viewpoints").size(), 1u);
    EXPECT_EQ(m.all("Viewpoints")[0]->child("Viewpoint"), nullptr);
    const XmlNode h = xml(entry(entries, house + "/markup.bcf"));
    EXPECT_TRUE(h.all("Viewpoints").empty()) << "no photo inside the inspection, no viewpoint";
    EXPECT_EQ(entry(entries, house + "/snapshot.png"), nullptr);
}

TEST(BcfExport, hostile_finding_text_stays_text_and_names_stay_inside) {
    TempDir dir("bcf-hostile");
    auto s = makeSample(dir / "insp");
    auto& st = *s.store;
    auto f = *st.finding(s.findings[0]);
    f.title = std::string("]]><Topic Guid=\"x\"/> & <!-- \x01\x07\x1b[31m \xff ") + "\xed\xa0\x80 end";
    f.text = std::string(1 << 20, 'A') + "<![CDATA[ ]]> &#0; \x0c";
    f.notes = "</Comment></Markup><?xml ?>";
    f.responsible = "\"quoted\" <resp@site>";
    f.category = "../../../etc";
    f.due_date = "2026-02-30</DueDate>";
    st.updateFinding(f, "O'Brien <ob@x>");
    auto snap = loadSnapshot(st);
    snap.findings.at(0).clause_ids = {"../../x", "1926.100(a)"};  // as a hand-made store could hold them
    const auto entries = unzip(dir, exportBcf(snap));
    std::vector<std::string> topics;
    EXPECT_EQ(join(archiveProblems(entries, &topics)), "");
    EXPECT_EQ(topics.size(), 3u);
    static const std::regex name("bcf\\.version|[0-9a-f]{8}-[0-9a-f]{4}-5[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}/"
                                 "(markup\\.bcf|viewpoint\\.bcfv|snapshot\\.png)?");
    for (const auto& e : entries) EXPECT_TRUE(std::regex_match(e.name, name)) << e.name;
    const std::string guid = bcfTopicGuid(snap.info.uuid, s.findings[0]);
    const XmlNode m = xml(entry(entries, guid + "/markup.bcf"));
    const XmlNode* t = m.child("Topic");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->childText("Title"), xmlCleanText(f.title));
    EXPECT_EQ(t->childText("Title").rfind("]]><Topic Guid=\"x\"/> & <!-- ", 0), 0u);
    EXPECT_EQ(t->childText("AssignedTo"), "\"quoted\" <resp@site>");
    EXPECT_EQ(t->childText("ModifiedAuthor"), "O'Brien <ob@x>");
    EXPECT_EQ(t->child("DueDate"), nullptr) << "not a date";
    EXPECT_NE(t->childText("Description").find("Due: 2026-02-30</DueDate>"), std::string::npos);
    EXPECT_NE(t->childText("Description").find(std::string(1 << 20, 'A')), std::string::npos) << "1 MB of text kept";
    EXPECT_EQ(m.all("Comment").at(0)->childText("Comment"), "</Comment></Markup><?xml ?>");
    std::set<std::string> labels;
    for (const auto* l : t->all("Labels")) labels.insert(l->text);
    EXPECT_TRUE(labels.count("../../../etc"));
    EXPECT_TRUE(labels.count("../../x")) << "a citation of no known form is a label as written";
}

TEST(BcfExport, the_cli_path_writes_the_file_whole) {
    TempDir dir("bcf-file");
    { auto s = makeSample(dir / "insp"); }
    const auto out = dir / "issues.bcfzip";
    int last = -1;
    bool monotonic = true;
    exportInspection(dir / "insp", ExportFormat::Bcf, out, [&](int done, int) {
        monotonic = monotonic && done >= last;
        last = done;
        return true;
    });
    EXPECT_TRUE(monotonic);
    EXPECT_EQ(last, 100);
    EXPECT_FALSE(std::filesystem::exists(out.string() + ".partial"));
    std::string error;
    const auto entries = readZip(out, &error);
    EXPECT_EQ(error, "");
    EXPECT_EQ(join(archiveProblems(entries)), "");
    EXPECT_EQ(entries.front().name, "bcf.version");
    EXPECT_THROW(exportInspection(dir / "insp", ExportFormat::Bcf, dir / "x.bcfzip", [](int, int) { return false; }),
                 ExportCancelled);
}
