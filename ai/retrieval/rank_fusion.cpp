#include "ai/retrieval/rank_fusion.hpp"

#include <algorithm>
#include <unordered_map>

namespace sitewalk::ai::retrieval {

std::vector<FusedItem> reciprocalRankFusion(const std::vector<std::vector<std::string>>& lists, double k) {
    std::vector<FusedItem> items;
    std::unordered_map<std::string, std::size_t> at;
    for (std::size_t l = 0; l < lists.size(); ++l) {
        for (std::size_t r = 0; r < lists[l].size(); ++r) {
            const std::string& id = lists[l][r];
            auto [it, fresh] = at.emplace(id, items.size());
            if (fresh) items.push_back({id, 0.0, std::vector<int>(lists.size(), 0)});
            FusedItem& item = items[it->second];
            if (item.ranks[l] != 0) continue;  // a duplicate within one list counts once
            item.ranks[l] = static_cast<int>(r) + 1;
            item.score += 1.0 / (k + static_cast<double>(r + 1));
        }
    }
    std::stable_sort(items.begin(), items.end(),
                     [](const FusedItem& a, const FusedItem& b) { return a.score > b.score; });
    return items;
}

}  // namespace sitewalk::ai::retrieval
