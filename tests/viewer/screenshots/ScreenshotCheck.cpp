// viewer_screenshot_check --viewer PATH (--mesh OBJ | --generate-mesh) [--chapter-mesh N=OBJ ...] --out DIR
//                         [--student]
//
// Runs the viewer offscreen for every chapter mode it lists (`viewer --list-modes`) and checks the
// pixels of each frame against what the mode's look promises: the mesh covers a plausible share
// of the frame; plain shading adds no colours; colormaps show many distinct colours; textures show
// both checker colours; line work changes the plain picture of the same mesh. Chapter N's modes
// use the --chapter-mesh given for N (chapter 7 needs a disk, chapter 8 a closed surface with
// handles), the others the --mesh. It also checks a few keys and clicks (normal lines, smoothing
// steps, the flat view alone, Hodge parts, basis steps, trees, singularities), the status line, and
// that a bad OBJ gets the loader's message.
// --student: the student build, where an exercise may be a stub: the viewer must then exit with
// status 3, say "not implemented" on the terminal and in the picture, and still write it.
//
// It reruns itself under `xvfb-run -a` and exits with 77 (ctest: skipped) when that is missing.

#include <dec/MeshGenerators.h>
#include <dec/MeshIO.h>
#include <dec/viewer/Png.h>
#include <dec/viewer/Scene.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using dec::viewer::Image;

int failures = 0;

void check(bool ok, const std::string& what)
{
    std::cout << (ok ? "  ok    " : "  FAIL  ") << what << std::endl;
    if (!ok) ++failures;
}

bool onPath(const std::string& program)
{
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty() && access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    return false;
}

std::string quote(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct Run {
    int status = -1;
    std::string out, err;
};

// Runs the viewer with `args`, output kept in DIR/<tag>.out and .err.
Run runViewer(const std::string& viewer, const std::vector<std::string>& args, const std::string& dir, const std::string& tag)
{
    std::string command = quote(viewer);
    for (const std::string& a : args) command += " " + quote(a);
    command += " > " + quote(dir + "/" + tag + ".out") + " 2> " + quote(dir + "/" + tag + ".err");
    const int raw = std::system(command.c_str());
    Run r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
    r.out = readText(dir + "/" + tag + ".out");
    r.err = readText(dir + "/" + tag + ".err");
    return r;
}

struct ModeInfo {
    int chapter = 0;
    std::string name, look;
};

const std::array<std::uint8_t, 3> kBackground = {
    static_cast<std::uint8_t>(std::lround(dec::viewer::colors::background.r * 255)),
    static_cast<std::uint8_t>(std::lround(dec::viewer::colors::background.g * 255)),
    static_cast<std::uint8_t>(std::lround(dec::viewer::colors::background.b * 255))};

int channelDistance(const std::array<std::uint8_t, 3>& a, const std::array<std::uint8_t, 3>& b)
{
    return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

struct Metrics {
    double coverage = 0;      // share of the frame that is not background
    int hues = 0;             // distinct chromaticities among the mesh's pixels
    double orange = 0;        // share of mesh pixels in the checkerboard's orange
    double neutral = 0;       // share of mesh pixels without hue
};

Metrics measure(const Image& image)
{
    Metrics m;
    long mesh = 0, orange = 0, neutral = 0;
    std::map<std::pair<int, int>, int> bins;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const auto p = image.pixel(x, y);
            if (channelDistance(p, kBackground) <= 8) continue;
            ++mesh;
            const int r = p[0], g = p[1], b = p[2], sum = r + g + b;
            if (r > g + 30 && g > b + 20) ++orange;
            if (std::max({r, g, b}) - std::min({r, g, b}) <= 12) ++neutral;
            // Chromaticity (r, g) / (r + g + b) does not change with shading; binned at 1/48.
            if (sum > 60) ++bins[{48 * r / sum, 48 * g / sum}];
        }
    }
    m.coverage = static_cast<double>(mesh) / (static_cast<double>(image.width) * image.height);
    for (const auto& [bin, count] : bins) m.hues += count >= 4;  // ignore stray edge pixels
    m.orange = mesh ? static_cast<double>(orange) / mesh : 0;
    m.neutral = mesh ? static_cast<double>(neutral) / mesh : 0;
    return m;
}

// Share of pixels where two frames of the same size differ by more than 40 in some channel.
double differingShare(const Image& a, const Image& b, std::array<long, 3>* bluish = nullptr)
{
    if (a.width != b.width || a.height != b.height) return 1.0;
    long differing = 0, blue = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const auto p = a.pixel(x, y), q = b.pixel(x, y);
            if (channelDistance(p, q) <= 40) continue;
            ++differing;
            blue += p[2] > p[0] + 40;
        }
    if (bluish) *bluish = {differing, blue, 0};
    return static_cast<double>(differing) / (static_cast<double>(a.width) * a.height);
}

// Share of pixels that are line work (more than 40 off the plain frame) in exactly one of the two
// frames: where the lines lie, whatever their colour.
double lineMaskDifference(const Image& a, const Image& b, const Image& plain)
{
    if (a.width != b.width || a.height != b.height || a.width != plain.width || a.height != plain.height) return 1.0;
    long differing = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const auto p = plain.pixel(x, y);
            differing += (channelDistance(a.pixel(x, y), p) > 40) != (channelDistance(b.pixel(x, y), p) > 40);
        }
    return static_cast<double>(differing) / (static_cast<double>(a.width) * a.height);
}

// Pixels of the bottom strip (the status line) that are dark panel, light text, or error red.
struct StatusPixels {
    double panel = 0;
    long text = 0, errorText = 0;
};

StatusPixels statusLine(const Image& image, int rows)
{
    StatusPixels s;
    long panel = 0, total = 0;
    for (int y = image.height - rows; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const auto p = image.pixel(x, y);
            ++total;
            if (std::max({p[0], p[1], p[2]}) < 100) ++panel;  // the panel is translucent
            if (std::min({p[0], p[1], p[2]}) > 200) ++s.text;
            if (p[0] > 200 && p[1] < 170 && p[2] < 150 && p[1] > 90) ++s.errorText;
        }
    s.panel = static_cast<double>(panel) / std::max(total, 1L);
    return s;
}

std::string format(double x)
{
    std::ostringstream s;
    s.precision(3);
    s << x;
    return s.str();
}

int rerunUnderXvfb(int argc, char** argv)
{
    if (!onPath("xvfb-run")) {
        std::cout << "SKIP: xvfb-run not found; install the xvfb package (Debian: apt-get install xvfb) to run the "
                     "viewer screenshot test\n";
        return 77;
    }
    setenv("DEC_SCREENSHOT_CHECK_UNDER_XVFB", "1", 1);
    std::vector<const char*> args = {"xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", argv[0]};
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) self[n] = '\0', args[4] = self;
    for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
    args.push_back(nullptr);
    execvp("xvfb-run", const_cast<char* const*>(args.data()));
    std::cout << "cannot start xvfb-run: " << std::strerror(errno) << '\n';
    return 1;
}

}  // namespace

int main(int argc, char** argv)
{
    std::string viewer, meshPath, out;
    std::map<int, std::string> chapterMeshes;
    bool student = false, generate = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--viewer" && i + 1 < argc) viewer = argv[++i];
        else if (a == "--mesh" && i + 1 < argc) meshPath = argv[++i];
        else if (a == "--chapter-mesh" && i + 1 < argc && std::strchr(argv[i + 1], '=')) {
            const std::string spec = argv[++i];
            chapterMeshes[std::atoi(spec.substr(0, spec.find('=')).c_str())] = spec.substr(spec.find('=') + 1);
        } else if (a == "--out" && i + 1 < argc)
            out = argv[++i];
        else if (a == "--student") student = true;
        else if (a == "--generate-mesh") generate = true;
        else {
            std::cerr << "usage: viewer_screenshot_check --viewer PATH (--mesh OBJ | --generate-mesh) [--chapter-mesh "
                         "N=OBJ ...] "
                         "--out DIR [--student]\n";
            return 2;
        }
    }
    if (viewer.empty() || out.empty() || (meshPath.empty() && !generate)) {
        std::cerr << "viewer_screenshot_check: --viewer, --out and a mesh are required\n";
        return 2;
    }
    if (!std::getenv("DEC_SCREENSHOT_CHECK_UNDER_XVFB")) return rerunUnderXvfb(argc, argv);

    std::system(("mkdir -p " + quote(out)).c_str());
    if (generate) {
        meshPath = out + "/icosphere.obj";
        dec::writeOBJ(dec::generate::icosphere(8), meshPath);
        std::cout << "no shipped mesh found: using a generated icosphere\n";
    }
    // A flat disk whose texture coordinates are its x and y, for the plain viewer's texture view.
    dec::Mesh disk = dec::generate::disk(10);
    disk.texcoord = dec::VertexData<dec::Vector2>(static_cast<std::size_t>(disk.nVertices()), dec::Vector2::Zero());
    for (dec::Vertex v : disk.vertices()) disk.texcoord[v] = dec::Vector2(disk.position[v].x(), disk.position[v].y());
    disk.hasTexcoords = true;
    const std::string diskPath = out + "/disk-texcoords.obj";
    dec::writeOBJ(disk, diskPath);

    // Chapters 7 and 8 cannot use a sphere: without a shipped mesh they get generated ones.
    if (!chapterMeshes.count(7)) {
        chapterMeshes[7] = out + "/hemisphere.obj";
        dec::writeOBJ(dec::generate::hemisphere(16), chapterMeshes[7]);
    }
    if (!chapterMeshes.count(8)) {
        chapterMeshes[8] = out + "/genus-2.obj";
        dec::writeOBJ(dec::generate::genusSurface(2, 2), chapterMeshes[8]);
    }
    auto meshFor = [&](int chapter) { return chapterMeshes.count(chapter) ? chapterMeshes[chapter] : meshPath; };

    std::cout << (student ? "student" : "reference") << " viewer " << viewer << "\nmesh " << meshPath << '\n';
    for (const auto& [chapter, path] : chapterMeshes) std::cout << "chapter " << chapter << " mesh " << path << '\n';
    const Run list = runViewer(viewer, {"--list-modes"}, out, "list-modes");
    std::vector<ModeInfo> modes;
    std::istringstream lines(list.out);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream fields(line);
        ModeInfo m;
        if (fields >> m.chapter >> m.name >> m.look) modes.push_back(m);
    }
    check(list.status == 0 && !modes.empty(), "viewer --list-modes lists the modes");
    if (modes.empty()) return 1;

    const std::string size = "320x240";
    auto frame = [&](const ModeInfo& m, const std::string& tag, const std::vector<std::string>& extra, Run* run) {
        const std::string mesh = m.chapter == 0 && m.look == "texture" ? diskPath : meshFor(m.chapter);
        const std::string png = out + "/" + tag + ".png";
        std::remove(png.c_str());
        std::vector<std::string> args = {mesh, "--chapter", std::to_string(m.chapter), "--mode", m.name, "--size", size,
                                         "--screenshot", png};
        args.insert(args.end(), extra.begin(), extra.end());
        *run = runViewer(viewer, args, out, tag);
        Image image;
        try {
            image = dec::viewer::readPNG(png);
        } catch (const std::exception& e) {
            check(false, tag + ": the screenshot can be read (" + e.what() + "; viewer said: " + run->err + ")");
        }
        return image;
    };

    // The plain shaded frame of each chapter's mesh, which line work must change.
    std::map<std::string, Image> plainFrames;
    auto plainFor = [&](int chapter) -> const Image& {
        const std::string mesh = meshFor(chapter);
        if (!plainFrames.count(mesh)) {
            Run plainRun;
            const std::string tag = "plain-shaded-" + std::to_string(plainFrames.size());
            std::vector<std::string> args = {
                mesh, "--size", size, "--overlay", "none", "--screenshot", out + "/" + tag + ".png"};
            plainRun = runViewer(viewer, args, out, tag);
            Image image;
            try {
                image = dec::viewer::readPNG(out + "/" + tag + ".png");
            } catch (const std::exception& e) {
                check(false, tag + ": the plain frame of " + mesh + " can be read (" + e.what() + ")");
            }
            plainFrames[mesh] = image;
        }
        return plainFrames[mesh];
    };
    const Image plain = plainFor(0);

    for (const ModeInfo& m : modes) {
        const std::string tag = "c" + std::to_string(m.chapter) + "-" + m.name;
        std::cout << tag << " (" << m.look << ")\n";
        Run run;
        const Image image = frame(m, tag, {"--overlay", "none"}, &run);
        if (image.width == 0) continue;
        const bool computed = run.status == 0;
        if (student) {
            check(run.status == 0 || run.status == 3, tag + ": exit status 0, or 3 for an exercise not implemented (got " +
                                                          std::to_string(run.status) + ")");
        } else {
            check(run.status == 0, tag + ": exit status 0 (got " + std::to_string(run.status) + "; " + run.err + ")");
        }
        const Metrics metrics = measure(image);
        check(image.width == 320 && image.height == 240, tag + ": the frame has the requested size");
        check(image.pixel(0, 0) == kBackground && image.pixel(319, 0) == kBackground, tag + ": corners show the background");
        check(metrics.coverage > 0.08 && metrics.coverage < 0.95, tag + ": the mesh covers " + format(metrics.coverage) + " of the frame");
        if (run.status == 3) {
            check(run.err.find("not implemented: ") != std::string::npos, tag + ": the terminal says what is not implemented");
            Run withText;
            const Image shown = frame(m, tag + "-status", {"--overlay", "all"}, &withText);
            check(statusLine(shown, 24).errorText > 20, tag + ": the picture shows the message in the status line");
            continue;
        }
        if (!computed) continue;
        // Grey, plus at most the warm tint of an open surface's back side (each may straddle two bins).
        if (m.look == "shaded") check(metrics.hues <= 4, tag + ": plain shading adds no colours (" + std::to_string(metrics.hues) + " hues)");
        if (m.look == "colormap") check(metrics.hues >= 24, tag + ": the colormap shows many colours (" + std::to_string(metrics.hues) + " hues)");
        if (m.look == "texture")
            check(metrics.orange > 0.15 && metrics.neutral > 0.15,
                  tag + ": both checker colours show (" + format(metrics.orange) + " orange, " + format(metrics.neutral) + " light)");
        if (m.look == "lines") {
            const double share = differingShare(image, plainFor(m.chapter));
            check(share > 0.005, tag + ": the lines change " + format(share) + " of the frame");
        }
    }

    // Keys with a visible effect: normal lines in chapter 5, smoothing steps in chapter 6.
    auto findMode = [&](int chapter, const std::string& name) {
        return std::find_if(modes.begin(), modes.end(),
                            [&](const ModeInfo& m) { return m.chapter == chapter && (name.empty() || m.name == name); });
    };
    if (const auto m = findMode(5, ""); m != modes.end()) {
        Run a, b;
        const Image without = frame(*m, "c5-lines-off", {"--overlay", "none"}, &a);
        const Image with = frame(*m, "c5-lines-on", {"--overlay", "none", "--keys", "n"}, &b);
        if (a.status == 0 && b.status == 0) {
            std::array<long, 3> counts{};
            const double share = differingShare(with, without, &counts);
            check(share > 0.005 && counts[1] > counts[0] / 2, "c5: key n draws blue normal lines (" + format(share) + " of the frame)");
        }
    }
    if (const auto m = findMode(6, "smooth"); m != modes.end()) {
        Run a, b;
        const Image before = frame(*m, "c6-smooth-0", {"--overlay", "none"}, &a);
        const Image after = frame(*m, "c6-smooth-3", {"--overlay", "none", "--keys", "sss"}, &b);
        if (b.status == 0)
            check(differingShare(before, after) > 0.01, "c6: three smoothing steps change the shape");
        else
            check(student && b.status == 3 && b.err.find("not implemented: ") != std::string::npos,
                  "c6: smoothing steps run, or report the stub in the student build (status " + std::to_string(b.status) + ")");
    }

    // A key that must change the picture: `keys` against `baseKeys` (empty: none) in the same mode.
    // In the student build a stub may leave both frames alike; it must then say so (status 3).
    // With `byPlace`, only where the lines lie counts, not their colour.
    auto keyChanges = [&](const ModeInfo& m, const std::string& keys, const std::string& baseKeys, double least,
                          const std::string& what, bool byPlace = false) {
        Run a, b;
        std::vector<std::string> baseArgs = {"--overlay", "none"};
        if (!baseKeys.empty()) baseArgs.insert(baseArgs.end(), {"--keys", baseKeys});
        const std::string stem = "c" + std::to_string(m.chapter) + "-" + m.name + "-keys-";
        const Image before = frame(m, stem + (baseKeys.empty() ? "none" : baseKeys), baseArgs, &a);
        const Image after = frame(m, stem + keys, {"--overlay", "none", "--keys", keys}, &b);
        if (a.status == 0 && b.status == 0) {
            const double share =
                byPlace ? lineMaskDifference(before, after, plainFor(m.chapter)) : differingShare(before, after);
            check(share > least,
                  "c" + std::to_string(m.chapter) + ": " + what + " (" + format(share) + " of the frame)");
        } else {
            check(student && b.status == 3 && b.err.find("not implemented: ") != std::string::npos,
                  "c" + std::to_string(m.chapter) + ": " + what + ", or the stub is reported (status " +
                      std::to_string(b.status) + ")");
        }
        return after;
    };
    if (const auto m = findMode(7, "flatten"); m != modes.end()) {
        const Image alone = keyChanges(*m, "t", "", 0.05, "key t shows the flat view alone");
        const double coverage = measure(alone).coverage;
        check(coverage > 0.08 && coverage < 0.95,
              "c7: the flat view alone covers " + format(coverage) + " of the frame");
    }
    if (const auto m = findMode(8, "hodge"); m != modes.end()) {
        const char* const parts[] = {"o", "e", "x", "g"};
        const char* const names[] = {"omega", "exact", "coexact", "harmonic"};
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j)
                keyChanges(*m, parts[j], parts[i], 0.003,
                           std::string("the ") + names[j] + " part's arrows lie elsewhere than the " + names[i] +
                               " part's",
                           true);
    }
    if (const auto m = findMode(8, "harmonic"); m != modes.end())
        keyChanges(*m, "]", "", 0.003, "key ] steps to another basis form and loop", true);
    if (const auto m = findMode(8, "generators"); m != modes.end())
        keyChanges(*m, "t", "", 0.01, "key t draws the tree and cotree");

    // Field design: shift+click on the surface steps a vertex through +1, -1 and back to none. The
    // automatic singularities follow; on a surface with chi < 0 (the default genus-2) the -1 step
    // leaves only the oldest of them, so three clicks give back the first picture exactly.
    if (const auto m = findMode(8, "connection"); m != modes.end()) {
        const Image& surface = plainFor(8);
        int px = -1, py = -1;
        long best = -1;
        for (int y = 0; y < surface.height && surface.width > 0; ++y)
            for (int x = 0; x < surface.width; ++x) {
                const long d = long(x - surface.width / 2) * (x - surface.width / 2) +
                               long(y - surface.height / 2) * (y - surface.height / 2);
                if (channelDistance(surface.pixel(x, y), kBackground) > 8 && (best < 0 || d < best))
                    best = d, px = x, py = y;
            }
        check(px >= 0, "c8: the plain frame shows the surface to click on");
        if (px >= 0) {
            const std::string at = "shift+" + std::to_string(px) + "," + std::to_string(py);
            Run none, one, three;
            const Image before = frame(*m, "c8-click-0", {"--overlay", "none"}, &none);
            const Image once = frame(*m, "c8-click-1", {"--overlay", "none", "--click", at}, &one);
            const Image thrice =
                frame(*m, "c8-click-3", {"--overlay", "none", "--click", at, "--click", at, "--click", at}, &three);
            const std::string said = one.out + one.err, saidThrice = three.out + three.err;
            check(said.find("index +1") != std::string::npos, "c8: a shift+click puts a +1 singularity on a vertex");
            check(saidThrice.find("index -1") != std::string::npos &&
                      saidThrice.find("no singularity") != std::string::npos,
                  "c8: shift+clicks step the vertex through -1 and back to none");
            check(differingShare(before, once) > 0.0005,
                  "c8: the click changes the picture (" + format(differingShare(before, once)) + ")");
            check(differingShare(before, thrice) == 0.0, "c8: three clicks on one vertex give back the first picture");
            if (!student) {
                const double moved = lineMaskDifference(before, once, surface);
                check(one.status == 0 && three.status == 0 && moved > 0.01,
                      "c8: the field is recomputed after the click (arrows move in " + format(moved) +
                          " of the frame)");
            }
        }
    }

    // The status line: a dark panel with light text along the bottom.
    Run statusRun;
    const Image withStatus = frame({0, "shaded", "shaded"}, "plain-status", {"--overlay", "all"}, &statusRun);
    if (withStatus.width > 0) {
        const StatusPixels s = statusLine(withStatus, 20);
        check(s.panel > 0.5 && s.text > 30, "the status line is drawn (" + format(s.panel) + " panel, " + std::to_string(s.text) + " text pixels)");
    }

    // A broken OBJ: the loader's message (file and line), exit status 1, no crash.
    const std::string broken = out + "/broken.obj";
    std::ofstream(broken) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n";
    const Run bad = runViewer(viewer, {broken, "--screenshot", out + "/broken.png"}, out, "broken");
    check(bad.status == 1 && bad.err.find("broken.obj:4:") != std::string::npos,
          "a bad OBJ gets the loader's message and status 1 (got " + std::to_string(bad.status) + ": " + bad.err + ")");

    std::cout << (failures ? std::to_string(failures) + " check(s) failed" : "all checks passed") << " (frames in " << out << ")\n";
    return failures ? 1 : 0;
}
