#pragma once
// The exception every TODO stub throws. Its message names the exercise, e.g.
// "Coding 4: Mesh::buildLaplacian", so a program that reaches a stub can say which one.

#include <stdexcept>
#include <string>

namespace dec {

class NotImplemented : public std::logic_error {
public:
    explicit NotImplemented(const std::string& exercise)
        : std::logic_error(exercise), exercise_(exercise) {}

    // The exercise label given by the stub ("Coding 4: Mesh::buildLaplacian").
    const std::string& exercise() const { return exercise_; }

private:
    std::string exercise_;
};

}  // namespace dec
