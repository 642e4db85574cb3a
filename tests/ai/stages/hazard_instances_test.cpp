// Gathering unsafe frames into hazards: by category, clause and place; one finding per hazard.
#include <gtest/gtest.h>

#include "ai/stages/hazard_instances.hpp"

using namespace sitewalk;
using ai::stages::clusterObservations;
using ai::stages::HazardInstance;
using ai::stages::Observation;
using core::HazardCategory;

namespace {

core::HazardPlace at(double x, double y, double u = 0.3) {
    core::HazardPlace p;
    p.kind = core::PlacementKind::Floor;
    p.position = {x, y, -0.3};
    p.uncertainty_m = u;
    return p;
}

Observation seen(core::Id frame, double t, HazardCategory c, std::optional<core::HazardPlace> place,
                 std::vector<std::string> clauses = {"1926.405(a)(2)"}) {
    return {frame, t, c, 4, std::move(clauses), std::move(place), "cord in water"};
}

}  // namespace

// Scene A's A4 and A5: two cords in water, both electrical, 4 m apart, seen one after the
// other. By category they were one finding; by place they are two.
TEST(HazardInstances, two_hazards_of_one_category_at_different_places_stay_apart) {
    const auto h = clusterObservations({seen(1, 10, HazardCategory::Electrical, at(2, 0)),
                                        seen(2, 11, HazardCategory::Electrical, at(2.2, 0.1)),
                                        seen(3, 12, HazardCategory::Electrical, at(6, 1)),
                                        seen(4, 13, HazardCategory::Electrical, at(6.1, 0.9)),
                                        seen(5, 40, HazardCategory::Electrical, at(2.1, -0.1))});
    ASSERT_EQ(h.size(), 2u);
    EXPECT_EQ(h[0].id(), "H1");
    EXPECT_EQ(h[0].frame_ids, (std::vector<core::Id>{1, 2, 5}));  // seen again later at the same place
    EXPECT_EQ(h[1].frame_ids, (std::vector<core::Id>{3, 4}));
    ASSERT_TRUE(h[0].place && h[1].place);
    EXPECT_NEAR(h[0].place->position.x(), 2.1, 1e-9);
    EXPECT_NEAR(h[1].place->position.x(), 6.05, 1e-9);
    EXPECT_LT(h[0].place->uncertainty_m, 0.3);  // three looks narrow it down
    EXPECT_EQ(h[0].t_begin, 10);
    EXPECT_EQ(h[0].t_end, 40);
}

TEST(HazardInstances, the_same_place_with_another_category_or_unrelated_clauses_is_another_hazard) {
    const auto h = clusterObservations({seen(1, 1, HazardCategory::Electrical, at(2, 0)),
                                        seen(2, 2, HazardCategory::Housekeeping, at(2, 0), {"1926.25(a)"}),
                                        seen(3, 3, HazardCategory::Electrical, at(2.1, 0), {"1926.1053(b)(1)"}),
                                        seen(4, 4, HazardCategory::Electrical, at(2.1, 0), {"1926.405(j)(1)"})});
    ASSERT_EQ(h.size(), 3u);
    EXPECT_EQ(h[0].frame_ids, (std::vector<core::Id>{1, 4}));  // 405(a)(2) and 405(j)(1): one section
    EXPECT_EQ(h[1].category, HazardCategory::Housekeeping);
    EXPECT_EQ(h[2].frame_ids, std::vector<core::Id>{3});
    EXPECT_EQ(h[0].clause_ids, (std::vector<std::string>{"1926.405(a)(2)", "1926.405(j)(1)"}));
}

// Without a place (a video, no box) the frames of a category join while they follow each
// other, as episodes did; a long gap starts another hazard.
TEST(HazardInstances, frames_without_a_place_join_the_last_hazard_of_their_category_within_the_gap) {
    const auto h = clusterObservations({seen(1, 0, HazardCategory::Falls, std::nullopt),
                                        seen(2, 5, HazardCategory::Falls, std::nullopt),
                                        seen(3, 30, HazardCategory::Falls, std::nullopt),
                                        seen(4, 32, HazardCategory::Falls, at(1, 1))});
    ASSERT_EQ(h.size(), 2u);
    EXPECT_EQ(h[0].frame_ids, (std::vector<core::Id>{1, 2}));
    EXPECT_FALSE(h[0].place.has_value());
    EXPECT_EQ(h[1].frame_ids, (std::vector<core::Id>{3, 4}));  // the placed frame gives it its place
    ASSERT_TRUE(h[1].place.has_value());
    EXPECT_EQ(h[1].placed_observations, 1);
}

TEST(HazardInstances, the_same_observations_give_the_same_hazards) {
    std::vector<Observation> obs;
    for (int i = 0; i < 60; ++i)
        obs.push_back(seen(i + 1, i, i % 3 ? HazardCategory::Electrical : HazardCategory::StruckBy,
                           at((i * 7) % 11, (i * 3) % 5)));
    const auto a = clusterObservations(obs), b = clusterObservations(obs);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].frame_ids, b[i].frame_ids);
    std::size_t frames = 0;
    for (const auto& x : a) frames += x.frame_ids.size();
    EXPECT_EQ(frames, obs.size());  // every observation is in exactly one hazard
}

