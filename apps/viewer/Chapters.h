#pragma once
// The viewer's chapters. Each chapter file defines a dec::viewer::Mode and registers it with
// DEC_VIEWER_CHAPTER(number, summary, factory); chapter 0 is the plain viewer. Adding a chapter
// means adding one file here, nothing else.

#include <dec/viewer/Mode.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace dec::app {

struct ViewerChapter {
    int number;           // 0 for the plain viewer
    std::string summary;  // one line for --help
    std::function<std::unique_ptr<viewer::Mode>()> create;
};

// Every registered chapter, sorted by number on first use.
std::vector<ViewerChapter>& viewerChapters();

struct ViewerChapterRegistration {
    explicit ViewerChapterRegistration(ViewerChapter c) { viewerChapters().push_back(std::move(c)); }
};

}  // namespace dec::app

#define DEC_VIEWER_CONCAT_INNER(a, b) a##b
#define DEC_VIEWER_CONCAT(a, b) DEC_VIEWER_CONCAT_INNER(a, b)
#define DEC_VIEWER_CHAPTER(...) \
    static ::dec::app::ViewerChapterRegistration DEC_VIEWER_CONCAT(viewerChapter_, __LINE__)(::dec::app::ViewerChapter{__VA_ARGS__})
