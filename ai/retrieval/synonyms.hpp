#pragma once
// Construction-site words as cameras and captions use them, mapped to the wording of the
// regulations ("hard hat" -> "head protection protective helmets"). Our own table.
#include <string>
#include <vector>

namespace sitewalk::ai::retrieval {

struct SynonymGroup {
    std::vector<std::string> phrases;  // what a caption may say (lower case, spaces between words)
    std::string expansion;             // the regulation wording it stands for
    double weight = 0;                 // weight of the expansion terms; 0 = TokenizerConfig::synonym_weight
};

const std::vector<SynonymGroup>& constructionSynonyms();

}  // namespace sitewalk::ai::retrieval
