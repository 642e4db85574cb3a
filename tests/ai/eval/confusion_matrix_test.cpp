#include <gtest/gtest.h>

#include "ai/eval/confusion_matrix.hpp"

using sitewalk::ai::eval::ConfusionMatrix;

TEST(ConfusionMatrix, add_sorts_frames_into_the_four_cells_with_unsafe_as_positive) {
    ConfusionMatrix m;
    m.add(true, true);
    m.add(true, false);
    m.add(false, true);
    m.add(false, false);
    m.add(false, false);
    EXPECT_EQ(m.tp, 1);
    EXPECT_EQ(m.fn, 1);
    EXPECT_EQ(m.fp, 1);
    EXPECT_EQ(m.tn, 2);
    EXPECT_EQ(m.total(), 5);
}

TEST(ConfusionMatrix, metrics_follow_the_papers_equations) {
    // 71 unsafe frames caught, 7 missed, 16 false alarms, 54 safe frames right.
    const ConfusionMatrix m{71, 16, 54, 7};
    EXPECT_DOUBLE_EQ(m.accuracy(), (71.0 + 54.0) / 148.0);
    EXPECT_DOUBLE_EQ(m.precision(), 71.0 / 87.0);
    EXPECT_DOUBLE_EQ(m.recall(), 71.0 / 78.0);
    const double p = 71.0 / 87.0, r = 71.0 / 78.0;
    EXPECT_DOUBLE_EQ(m.f1(), 2 * p * r / (p + r));
}

TEST(ConfusionMatrix, zero_denominators_give_zero_not_nan) {
    const ConfusionMatrix empty;
    EXPECT_EQ(empty.accuracy(), 0.0);
    EXPECT_EQ(empty.precision(), 0.0);
    EXPECT_EQ(empty.recall(), 0.0);
    EXPECT_EQ(empty.f1(), 0.0);
    const ConfusionMatrix all_safe{0, 0, 10, 0};
    EXPECT_EQ(all_safe.accuracy(), 1.0);
    EXPECT_EQ(all_safe.precision(), 0.0);
}

TEST(ConfusionMatrix, sums_add_cell_by_cell) {
    ConfusionMatrix a{1, 2, 3, 4};
    a += ConfusionMatrix{10, 20, 30, 40};
    EXPECT_EQ(a.tp, 11);
    EXPECT_EQ(a.fp, 22);
    EXPECT_EQ(a.tn, 33);
    EXPECT_EQ(a.fn, 44);
}
