// `viewer MESH [--chapter N] [--mode M]`: looks at a mesh, and at what a chapter's exercises
// compute on it. The student build runs assignments/; `--reference` hands over to
// viewer-reference, linked with solutions/. `--screenshot` renders one frame offscreen and exits.

#include "Chapters.h"

#include "../common/BuildFlavor.h"
#include "../common/CommandLine.h"
#include "../common/LoadMesh.h"
#include "../common/Reexec.h"

#include <dec/MeshBuilder.h>
#include <dec/viewer/Png.h>
#include <dec/viewer/Viewer.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>

namespace dec::app {

std::vector<ViewerChapter>& viewerChapters()
{
    static std::vector<ViewerChapter> all;
    return all;
}

}  // namespace dec::app

namespace {

using dec::app::ViewerChapter;
using dec::cli::UsageError;

const char* const kUsage =
    "usage: viewer MESH [--chapter N] [--mode M] [--reference] [--keys KEYS]\n"
    "       viewer MESH [--chapter N] [--mode M] [--size WxH] [--overlay all|legend|none] [--click [shift+]X,Y ...]\n"
    "              --screenshot OUT.png\n"
    "       viewer --list-modes\n"
    "\n"
    "Shows MESH (an OBJ file; polygons are split into triangles) in a window: drag to orbit, right-drag\n"
    "to pan, scroll to zoom, h for the list of keys. --chapter picks what a chapter's exercises compute\n"
    "(your code; the reference solutions with --reference), --mode which of its views to start in\n"
    "(the number keys switch). --keys types keys at start, e.g. --keys sss for three smoothing steps.\n"
    "\n"
    "--screenshot renders one frame of --size pixels (default 1280x800) offscreen, writes it as PNG and\n"
    "exits; without a display it runs itself under xvfb-run (package xvfb) with Mesa's software OpenGL.\n"
    "--overlay chooses the text drawn on it (default all). --click X,Y clicks the surface at that pixel of\n"
    "the frame (from the top left; shift+X,Y with shift held) before the keys are typed; it may be repeated.\n"
    "--frames N first draws N frames as the window would (without multisampling on software OpenGL) and\n"
    "prints the mean wall-clock and CPU time per frame.\n"
    "\n"
    "Exit status: 0; 1 on errors (a bad OBJ file: the loader's message); 2 on usage errors; 3 when an\n"
    "exercise the view needs is not implemented (the picture is still written, with the message in it).\n";

std::vector<ViewerChapter> sortedChapters()
{
    std::vector<ViewerChapter> all = dec::app::viewerChapters();
    std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.number < b.number; });
    return all;
}

std::string chapterList()
{
    std::string list;
    for (const ViewerChapter& c : sortedChapters())
        if (c.number > 0) list += (list.empty() ? "" : ", ") + std::to_string(c.number);
    return list;
}

std::string chapterHelp()
{
    std::ostringstream out;
    out << "\nchapters and modes:\n";
    for (const ViewerChapter& c : sortedChapters()) {
        std::string names;
        for (const dec::viewer::ModeVariant& v : c.create()->variants()) names += (names.empty() ? "" : "|") + v.name;
        out << "  " << (c.number == 0 ? std::string("(none)") : "--chapter " + std::to_string(c.number)) << "  --mode "
            << names << "\n      " << c.summary << '\n';
    }
    return out.str();
}

// Prints "chapter mode look label" per variant, for scripts and the screenshot test.
void listModes()
{
    for (const ViewerChapter& c : sortedChapters())
        for (const dec::viewer::ModeVariant& v : c.create()->variants())
            std::cout << c.number << ' ' << v.name << ' ' << dec::viewer::lookName(v.look) << ' ' << v.label << '\n';
}

struct Choice {
    const ViewerChapter* chapter = nullptr;
    int variant = 0;
};

int variantIndex(const ViewerChapter& chapter, const std::string& name)
{
    const auto variants = chapter.create()->variants();
    for (std::size_t i = 0; i < variants.size(); ++i)
        if (variants[i].name == name) return static_cast<int>(i);
    return -1;
}

// --chapter and --mode: the chapter given (0 when none), or the one chapter that has the mode.
Choice choose(const std::vector<ViewerChapter>& chapters, const dec::cli::Arguments& args)
{
    Choice choice;
    if (args.has("--chapter")) {
        const long n = args.integer("--chapter", 0);
        for (const ViewerChapter& c : chapters)
            if (c.number == n) choice.chapter = &c;
        if (!choice.chapter)
            throw UsageError("chapter " + std::to_string(n) + " has no viewer mode in this build (chapters: " + chapterList() + ")");
    }
    if (!args.has("--mode")) {
        if (!choice.chapter) choice.chapter = &chapters.front();
        return choice;
    }
    const std::string mode = args.value("--mode");
    if (choice.chapter) {
        choice.variant = variantIndex(*choice.chapter, mode);
        if (choice.variant < 0) {
            std::string names;
            for (const auto& v : choice.chapter->create()->variants()) names += (names.empty() ? "" : ", ") + v.name;
            throw UsageError("chapter " + std::to_string(choice.chapter->number) + " has no mode '" + mode + "' (modes: " + names + ")");
        }
        return choice;
    }
    for (const ViewerChapter& c : chapters) {
        if (variantIndex(c, mode) >= 0) {
            choice.chapter = &c;
            choice.variant = variantIndex(c, mode);
            return choice;
        }
    }
    throw UsageError("no chapter has a mode '" + mode + "'");
}

std::pair<int, int> parseSize(const std::string& text)
{
    const std::size_t x = text.find('x');
    if (x == std::string::npos) throw UsageError("--size must look like 1280x800, not '" + text + "'");
    const long w = dec::cli::parseInteger(text.substr(0, x), "--size width");
    const long h = dec::cli::parseInteger(text.substr(x + 1), "--size height");
    if (w < 16 || h < 16 || w > 16384 || h > 16384) throw UsageError("--size must be between 16x16 and 16384x16384");
    return {static_cast<int>(w), static_cast<int>(h)};
}

struct Click {
    double x = 0, y = 0;
    bool shift = false;
};

// "X,Y" or "shift+X,Y": a pixel of the width × height frame, counted from the top left.
Click parseClick(std::string text, int width, int height)
{
    Click click;
    const std::string original = text;
    if (text.rfind("shift+", 0) == 0) click.shift = true, text = text.substr(6);
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos)
        throw UsageError("--click must look like 160,120 or shift+160,120, not '" + original + "'");
    click.x = dec::cli::parseNumber(text.substr(0, comma), "--click x");
    click.y = dec::cli::parseNumber(text.substr(comma + 1), "--click y");
    if (click.x < 0 || click.y < 0 || click.x >= width || click.y >= height)
        throw UsageError("--click " + original + " lies outside the " + std::to_string(width) + "x" +
                         std::to_string(height) + " frame");
    return click;
}

bool haveDisplay()
{
    const char* x = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wayland && *wayland);
}

bool onPath(const std::string& program)
{
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty() && access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    return false;
}

// Without a display, an offscreen frame still needs an X server: rerun this command under
// xvfb-run, which starts a virtual one (Mesa then renders in software). Returns on failure only.
int rerunUnderXvfb(int argc, char** argv)
{
    if (std::getenv("DEC_VIEWER_UNDER_XVFB") || !onPath("xvfb-run")) {
        std::cerr << "viewer: no display for OpenGL: set DISPLAY, or install xvfb so that screenshots can use xvfb-run\n";
        return 1;
    }
    setenv("DEC_VIEWER_UNDER_XVFB", "1", 1);
    const std::string self = dec::cli::executableDirectory() + "/" + (dec::isReferenceBuild() ? "viewer-reference" : "viewer");
    std::vector<const char*> args = {"xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", self.c_str()};
    for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
    args.push_back(nullptr);
    execvp("xvfb-run", const_cast<char* const*>(args.data()));
    std::cerr << "viewer: cannot start xvfb-run: " << std::strerror(errno) << '\n';
    return 1;
}

int run(int argc, char** argv, const std::vector<std::string>& argList)
{
    const dec::cli::Arguments args(
        argList, {"--chapter", "--mode", "--size", "--screenshot", "--keys", "--frames", "--overlay", "--click"},
        {"--list-modes", "--help", "-h"});
    if (args.flag("--help") || args.flag("-h")) {
        std::cout << kUsage << chapterHelp();
        return 0;
    }
    if (args.flag("--list-modes")) {
        listModes();
        return 0;
    }
    args.requirePositionalCount(1, 1);
    const std::vector<ViewerChapter> chapters = sortedChapters();
    const Choice choice = choose(chapters, args);
    const auto [width, height] = parseSize(args.value("--size", "1280x800"));
    const std::string overlay = args.value("--overlay", "all");
    if (overlay != "all" && overlay != "legend" && overlay != "none") throw UsageError("--overlay must be all, legend or none");
    const long frames = args.integer("--frames", 0);
    if (frames < 0) throw UsageError("--frames must not be negative");
    const bool offscreen = args.has("--screenshot") || frames > 0;
    if (args.has("--frames") && !args.has("--screenshot")) throw UsageError("--frames needs --screenshot");
    if (args.has("--click") && !args.has("--screenshot")) throw UsageError("--click needs --screenshot");
    std::vector<Click> clicks;
    for (const std::string& c : args.values("--click")) clicks.push_back(parseClick(c, width, height));

    const std::string meshPath = args.positional(0, "MESH");
    dec::Mesh mesh = dec::cli::loadMeshVerbose(meshPath, true);
    if (offscreen && !haveDisplay()) return rerunUnderXvfb(argc, argv);

    dec::viewer::ViewerOptions options;
    options.meshName = meshPath;
    options.width = offscreen ? 64 : width;
    options.height = offscreen ? 64 : height;
    options.visible = !offscreen;
    options.showStatus = overlay == "all";
    options.showLegend = overlay != "none";
    options.buildLabel = dec::isReferenceBuild() ? "reference" : "";
    dec::viewer::Viewer viewer(std::move(mesh), choice.chapter->create(), choice.variant, options);
    for (const Click& c : clicks) viewer.click(c.x, c.y, width, height, c.shift);
    if (args.has("--keys")) {
        try {
            viewer.typeKeys(args.value("--keys"));
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("--keys: ") + e.what());
        }
    }
    if (!offscreen) {
        viewer.run();
        return 0;
    }
    if (frames > 0) {
        const auto time = viewer.measureFrameTime(width, height, static_cast<int>(frames));
        std::cout << "frame time: " << time.wallMs << " ms wall, " << time.cpuMs << " ms CPU (" << frames << " frames of "
                  << width << "x" << height << ", " << viewer.mesh().nFaces() << " faces)\n";
    }
    const std::string out = args.value("--screenshot");
    dec::viewer::writePNG(viewer.render(width, height), out);
    std::cout << "wrote " << out << " (" << width << "x" << height << ")\n";
    return viewer.failureStatus();
}

}  // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    const bool reference = std::find(args.begin(), args.end(), "--reference") != args.end();
    if (reference && !dec::isReferenceBuild()) return dec::cli::handOverToReference("viewer", argc, argv);
    args.erase(std::remove(args.begin(), args.end(), "--reference"), args.end());
    if (args.empty()) {
        std::cerr << kUsage;
        return 2;
    }
    try {
        return run(argc, argv, args);
    } catch (const UsageError& e) {
        std::cerr << "viewer: " << e.what() << "\n\n" << kUsage;
        return 2;
    } catch (const dec::MeshError& e) {
        std::cerr << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "viewer: " << e.what() << '\n';
        return 1;
    }
}
