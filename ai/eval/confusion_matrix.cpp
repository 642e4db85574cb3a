#include "ai/eval/confusion_matrix.hpp"

namespace sitewalk::ai::eval {

static double ratio(double num, double den) { return den > 0 ? num / den : 0.0; }

void ConfusionMatrix::add(bool truth_unsafe, bool predicted_unsafe) {
    if (truth_unsafe) (predicted_unsafe ? tp : fn) += 1;
    else (predicted_unsafe ? fp : tn) += 1;
}

ConfusionMatrix& ConfusionMatrix::operator+=(const ConfusionMatrix& o) {
    tp += o.tp;
    fp += o.fp;
    tn += o.tn;
    fn += o.fn;
    return *this;
}

double ConfusionMatrix::accuracy() const { return ratio(tp + tn, total()); }
double ConfusionMatrix::precision() const { return ratio(tp, tp + fp); }
double ConfusionMatrix::recall() const { return ratio(tp, tp + fn); }
double ConfusionMatrix::f1() const {
    const double p = precision(), r = recall();
    return ratio(2.0 * p * r, p + r);
}

}  // namespace sitewalk::ai::eval
