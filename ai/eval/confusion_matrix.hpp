#pragma once
// Frame-level safe/unsafe scoring as in the paper (section 5, equations 1-4):
// "unsafe" is the positive class. Ratios with a zero denominator are 0.
namespace sitewalk::ai::eval {

struct ConfusionMatrix {
    int tp = 0;  // unsafe frame flagged unsafe
    int fp = 0;  // safe frame flagged unsafe (false alarm)
    int tn = 0;  // safe frame judged safe
    int fn = 0;  // unsafe frame judged safe (missed hazard)

    void add(bool truth_unsafe, bool predicted_unsafe);
    ConfusionMatrix& operator+=(const ConfusionMatrix& o);

    int total() const { return tp + fp + tn + fn; }
    double accuracy() const;   // (TP + TN) / (TP + TN + FP + FN)   eq. 1
    double precision() const;  // TP / (TP + FP)                    eq. 2
    double recall() const;     // TP / (TP + FN)                    eq. 3
    double f1() const;         // 2 P R / (P + R)                   eq. 4
};

}  // namespace sitewalk::ai::eval
