#pragma once
// What is wrong with a scene file: which file, which field (a JSON path such as
// `objects[3] (ladder_a1).height`) and the problem, in words a scene author can act on.
#include <stdexcept>
#include <string>

namespace sitewalk::robot::sim {

class SceneError : public std::runtime_error {
public:
    SceneError(std::string file, std::string field, std::string problem)
        : std::runtime_error(file + ": " + (field.empty() ? std::string() : field + ": ") + problem),
          file_(std::move(file)), field_(std::move(field)), problem_(std::move(problem)) {}
    const std::string& file() const { return file_; }
    const std::string& field() const { return field_; }
    const std::string& problem() const { return problem_; }

private:
    std::string file_, field_, problem_;
};

}  // namespace sitewalk::robot::sim
