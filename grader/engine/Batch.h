#pragma once
// Batch grading: every submission under a folder, each built out of tree with the grader kit
// (SubmissionBuild.h) and graded with its own runners, N at a time. Each submission's results
// are written the moment it finishes (a Gradescope results file and a summary per submission,
// and the CSV rewritten), so an interrupted batch loses nothing and --resume carries on.

#include "GraderKit.h"
#include "Judge.h"
#include "Report.h"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace dec::grader {

using SelectedTest = std::pair<const AssignmentSpec*, const TestSpec*>;

struct SubmissionOutcome {
    std::vector<TestResult> results;  // one per selected test, in order
    std::vector<std::string> notes;   // which files were graded, what was ignored
    double seconds = 0.0;
    bool interrupted = false;  // some tests did not run: the outcome must not be recorded
};

// Builds and grades one submission folder. `judge.workDir` is its private scratch folder;
// `judge.mode` is Isolated or Cumulative. Never throws for anything the submission does.
SubmissionOutcome gradeSubmission(const std::string& folder, const GraderKit& kit, const std::vector<SelectedTest>& tests,
                                  const JudgeOptions& judge, const MeshCatalog& meshes, double compileSeconds, int compileJobs);

// Gradescope's results.json for a submission: the reporter's, with the notes in its output.
nlohmann::json submissionResults(const SubmissionOutcome& outcome, const RunInfo& info);

struct BatchOptions {
    std::string submissionsDir;  // one sub-folder per submission, named after it
    int jobs = 1;
    std::string csvPath;         // default <jsonDir>/grades.csv
    std::string jsonDir;         // <name>.json (Gradescope) and <name>.summary.json per submission
    bool resume = false;         // skip submissions that already have a summary in jsonDir
    double compileSeconds = 120.0;
    JudgeOptions judge;          // workDir is the batch's scratch folder
};

// Grades the batch; returns 0 when every submission has its result, 1 when interrupted.
int runBatch(const BatchOptions& options, const GraderKit& kit, const std::vector<SelectedTest>& tests, const MeshCatalog& meshes,
             const RunInfo& info);

}  // namespace dec::grader
