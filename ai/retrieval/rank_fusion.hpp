#pragma once
// Reciprocal rank fusion: score(d) = sum over lists of 1 / (k + rank(d)), rank from 1.
#include <string>
#include <vector>

namespace sitewalk::ai::retrieval {

struct FusedItem {
    std::string id;
    double score = 0;
    std::vector<int> ranks;  // 1-based rank in each input list, 0 where absent
};

// Each list holds ids best first. Ties keep the order of first appearance.
std::vector<FusedItem> reciprocalRankFusion(const std::vector<std::vector<std::string>>& lists,
                                            double k = 60.0);

}  // namespace sitewalk::ai::retrieval
