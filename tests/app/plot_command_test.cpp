// End-to-end tests of `flypath plot` and `flypath preview`, run as a user runs them: the
// pictures' sizes read back from the files themselves (PNG header, SVG attributes, PDF media
// box), contact sheets byte-identical across runs and thread counts, and every bad input
// (unknown extension, missing folder, broken path file, bad options) an exit status with a
// clear message and nothing left behind, not even a temporary file.

#include <chrono>
#include <cstdint>
#include <regex>
#include <thread>

#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace {

using namespace flypath::testing;

std::string sourceFile(const std::string& relative) {
  return std::string(FLYPATH_SOURCE_DIR) + "/" + relative;
}

// The width and height in a PNG's IHDR chunk (big-endian at bytes 16 and 20); {-1, -1} if
// the bytes are not a PNG.
std::pair<long, long> pngSize(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
      bytes.compare(12, 4, "IHDR") != 0)
    return {-1, -1};
  const auto be32 = [&](size_t at) {
    long value = 0;
    for (size_t i = 0; i < 4; ++i) value = value * 256 + static_cast<std::uint8_t>(bytes[at + i]);
    return value;
  };
  return {be32(16), be32(20)};
}

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The text without the line breaks at its end.
std::string trimmedEnd(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

// The temporary files of atomic writes ("." + name + ".tmp-<pid>-<n>") in `folder`.
std::vector<std::string> temporaryFiles(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name[0] == '.' && contains(name, ".tmp-")) names.push_back(name);
  }
  return names;
}

// An integer constant `name = N;` of a source header, read from the header itself so the
// expected sizes follow it.
int headerConstant(const std::string& header, const std::string& name) {
  const std::string text = readFile(sourceFile(header));
  std::smatch match;
  if (!std::regex_search(text, match, std::regex(name + R"(\s*=\s*(\d+)\s*;)"))) {
    ADD_FAILURE() << "no constant " << name << " in " << header;
    return 0;
  }
  return std::stoi(match[1]);
}

// The path file with one more, misspelt, top-level key on its last line.
std::string withUnknownKey(const std::string& pathText) {
  std::string text = pathText;
  if (!text.empty() && text.back() != '\n') text += '\n';
  return text + "speeed: 3\n";
}

// --- plot ----------------------------------------------------------------------------------

class PlotCommand : public FlypathCli {
 protected:
  RunResult plot(const std::string& path, const fs::path& output,
                 std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {"plot", path, "-o", output.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }
  std::string orbit() const { return examplePath("orbit.yaml"); }
};

TEST_F(PlotCommand, WritesAPngOfTheDefaultSize) {
  const RunResult r = plot(orbit(), work_ / "orbit.png");
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(pngSize(readFile(work_ / "orbit.png")), std::make_pair(1600L, 1200L));
  EXPECT_EQ(workFiles(), std::set<std::string>{"orbit.png"});
  // Without -q it says what it drew; orbit.yaml is 8 s at 24 fps.
  EXPECT_TRUE(contains(r.err, "193 frames")) << r.err;
  EXPECT_TRUE(contains(r.err, (work_ / "orbit.png").string())) << r.err;
}

TEST_F(PlotCommand, SizeOptionSetsThePngSize) {
  const RunResult r = plot(orbit(), work_ / "orbit.png", {"--size", "1000x750", "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(pngSize(readFile(work_ / "orbit.png")), std::make_pair(1000L, 750L));
  // The smallest size allowed, and a non-square one the other way round.
  ASSERT_EQ(plot(orbit(), work_ / "small.png", {"--size", "960x720", "-q"}).status, 0);
  EXPECT_EQ(pngSize(readFile(work_ / "small.png")), std::make_pair(960L, 720L));
  ASSERT_EQ(plot(orbit(), work_ / "tall.png", {"--size", "960X1400", "-q"}).status, 0);
  EXPECT_EQ(pngSize(readFile(work_ / "tall.png")), std::make_pair(960L, 1400L));
}

TEST_F(PlotCommand, SvgIsAnXmlDocumentSizedInPixels) {
  const RunResult r = plot(orbit(), work_ / "orbit.svg", {"--size", "1000x750", "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const std::string svg = readFile(work_ / "orbit.svg");
  EXPECT_TRUE(startsWith(svg, "<?xml")) << svg.substr(0, 200);
  const size_t root = svg.find("<svg ");
  ASSERT_NE(root, std::string::npos);
  const std::string rootTag = svg.substr(root, svg.find('>', root) - root);
  EXPECT_TRUE(contains(rootTag, "width=\"1000px\"")) << rootTag;
  EXPECT_TRUE(contains(rootTag, "height=\"750px\"")) << rootTag;
  EXPECT_TRUE(contains(rootTag, "viewBox=\"0 0 1000 750\"")) << rootTag;
  EXPECT_EQ(trimmedEnd(svg).substr(trimmedEnd(svg).size() - 6), "</svg>");  // complete
}

TEST_F(PlotCommand, PdfIsACompleteDocumentSizedInPoints) {
  const RunResult r = plot(orbit(), work_ / "orbit.pdf", {"--size", "1000x750", "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const std::string pdf = readFile(work_ / "orbit.pdf");
  EXPECT_TRUE(startsWith(pdf, "%PDF-")) << pdf.substr(0, 20);
  const std::string end = trimmedEnd(pdf);
  ASSERT_GE(end.size(), 5u);
  EXPECT_EQ(end.substr(end.size() - 5), "%%EOF");
  EXPECT_TRUE(std::regex_search(pdf, std::regex(R"(/MediaBox\s*\[\s*0\s+0\s+1000\s+750\s*\])")));
}

TEST_F(PlotCommand, ExtensionIsCaseInsensitive) {
  const RunResult r = plot(orbit(), work_ / "ORBIT.PNG", {"--size", "960x720", "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(pngSize(readFile(work_ / "ORBIT.PNG")), std::make_pair(960L, 720L));
}

TEST_F(PlotCommand, DrawsAFlythroughWithItsScene) {
  const RunResult r = plot(examplePath("flythrough.yaml"), work_ / "with.png",
                           {"--scene", sourceFile("scenes/demo.yaml"), "--size", "960x720"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const std::string with = readFile(work_ / "with.png");
  EXPECT_EQ(pngSize(with), std::make_pair(960L, 720L));
  // The scene's objects are in the picture: it is not the plot of the path alone.
  ASSERT_EQ(plot(examplePath("flythrough.yaml"), work_ / "without.png", {"--size", "960x720", "-q"})
                .status,
            0);
  EXPECT_NE(with, readFile(work_ / "without.png"));
  EXPECT_EQ(workFiles(), (std::set<std::string>{"with.png", "without.png"}));
}

TEST_F(PlotCommand, EveryAndTicksSetTheMarkSteps) {
  const RunResult r =
      plot(orbit(), work_ / "marks.png", {"--size", "960x720", "--every", "5", "--ticks", "7"});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_TRUE(contains(r.err, "gaze every 5, ticks every 7")) << r.err;
  EXPECT_EQ(pngSize(readFile(work_ / "marks.png")), std::make_pair(960L, 720L));
  // Other steps, another picture.
  ASSERT_EQ(plot(orbit(), work_ / "default.png", {"--size", "960x720", "-q"}).status, 0);
  EXPECT_NE(readFile(work_ / "marks.png"), readFile(work_ / "default.png"));
  EXPECT_EQ(plot(orbit(), work_ / "zero.png", {"--every", "0"}).status, 2);
  EXPECT_FALSE(fs::exists(work_ / "zero.png"));
}

TEST_F(PlotCommand, PngIsByteIdenticalAcrossRuns) {
  ASSERT_EQ(plot(orbit(), work_ / "one.png", {"--size", "960x720", "-q"}).status, 0);
  ASSERT_EQ(plot(orbit(), work_ / "two.png", {"--size", "960x720", "-q"}).status, 0);
  EXPECT_EQ(readFile(work_ / "one.png"), readFile(work_ / "two.png"));
}

TEST_F(PlotCommand, SvgAndPdfAreByteIdenticalAcrossRuns) {
  for (const std::string ext : {".svg", ".pdf"}) {
    ASSERT_EQ(plot(orbit(), work_ / ("one" + ext), {"--size", "960x720", "-q"}).status, 0);
    // A second apart at least, so a date written into the file would differ.
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    ASSERT_EQ(plot(orbit(), work_ / ("two" + ext), {"--size", "960x720", "-q"}).status, 0);
    EXPECT_TRUE(readFile(work_ / ("one" + ext)) == readFile(work_ / ("two" + ext))) << ext;
  }
}

TEST_F(PlotCommand, UnknownExtensionExitsWith2AndWritesNothing) {
  const RunResult r = plot(orbit(), work_ / "x.jpg");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, (work_ / "x.jpg").string() + ": error: ")) << r.err;
  EXPECT_TRUE(contains(r.err, "'.jpg'")) << r.err;
  EXPECT_TRUE(contains(r.err, ".png, .svg or .pdf")) << r.err;
  const RunResult none = plot(orbit(), work_ / "noextension");
  EXPECT_EQ(none.status, 2) << describe(none);
  EXPECT_TRUE(contains(none.err, ".png, .svg or .pdf")) << none.err;
  EXPECT_TRUE(workFiles().empty());
  EXPECT_TRUE(temporaryFiles(work_).empty());
}

TEST_F(PlotCommand, OutputFolderThatIsAFileExitsWith1AndLeavesNoFile) {
  writeFile(work_ / "blocker", "");
  const RunResult r = plot(orbit(), work_ / "blocker" / "x.png");
  EXPECT_EQ(r.status, 1) << describe(r);
  EXPECT_EQ(r.err, (work_ / "blocker" / "x.png").string() + ": error: cannot write the file: " +
                       (work_ / "blocker").string() + " is a file, not a folder\n");
  EXPECT_EQ(workFiles(), std::set<std::string>{"blocker"});
  EXPECT_TRUE(temporaryFiles(work_).empty());
}

TEST_F(PlotCommand, PathFileErrorIsLocatedAndWritesNothing) {
  const std::string original = readFile(orbit());
  const fs::path bad = work_ / "bad.yaml";
  writeFile(bad, withUnknownKey(original));
  const size_t lastLine = lines(readFile(bad)).size();
  for (const std::string name : {"bad.png", "bad.svg", "bad.pdf"}) {
    const RunResult r = plot(bad.string(), work_ / name);
    EXPECT_EQ(r.status, 2) << name << "\n" << describe(r);
    EXPECT_TRUE(contains(
        r.err, bad.string() + ":" + std::to_string(lastLine) + ":1: error: unknown key 'speeed'"))
        << r.err;
  }
  EXPECT_EQ(workFiles(), std::set<std::string>{"bad.yaml"});
  EXPECT_TRUE(temporaryFiles(work_).empty());
}

TEST_F(PlotCommand, BadSizeExitsWith2AndWritesNothing) {
  for (const std::string size :
       {"100x100", "959x720", "960x719", "16385x800", "abc", "800x", "1000x750x2"}) {
    const RunResult r = plot(orbit(), work_ / "x.png", {"--size", size});
    EXPECT_EQ(r.status, 2) << size << "\n" << describe(r);
    EXPECT_TRUE(startsWith(r.err, "--size: error: ")) << size << "\n" << r.err;
    // Too small a size is told the minimum.
    if (size == "100x100") {
      EXPECT_TRUE(contains(r.err, "from 960x720 to 16384")) << r.err;
    }
  }
  EXPECT_TRUE(workFiles().empty());
  EXPECT_TRUE(temporaryFiles(work_).empty());
}

TEST_F(PlotCommand, BadSizeIsReportedBeforeThePathIsRead) {
  const RunResult r = plot(work_ / "no-such-path.yaml", work_ / "x.png", {"--size", "100x100"});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_TRUE(startsWith(r.err, "--size: error: ")) << r.err;
  EXPECT_FALSE(contains(r.err, "no-such-path")) << r.err;
}

TEST_F(PlotCommand, HelpListsPlotAndPreviewAndThePlotOptions) {
  const RunResult top = run({"--help"});
  EXPECT_EQ(top.status, 0) << describe(top);
  const std::string topHelp = top.out + top.err;
  EXPECT_TRUE(std::regex_search(topHelp, std::regex(R"((^|\n)\s*plot\s)"))) << topHelp;
  EXPECT_TRUE(std::regex_search(topHelp, std::regex(R"((^|\n)\s*preview\s)"))) << topHelp;

  const RunResult r = run({"plot", "--help"});
  EXPECT_EQ(r.status, 0) << describe(r);
  const std::string help = r.out + r.err;
  for (const std::string option : {"--scene", "--every", "--ticks", "--size", "-o", "--quiet"})
    EXPECT_TRUE(contains(help, option)) << option << " missing from\n" << help;
  EXPECT_TRUE(contains(help, ".png, .svg or .pdf")) << help;
}

// --- preview -------------------------------------------------------------------------------

class PreviewCommand : public FlypathCli {
 protected:
  // preview of the demo scene along `path` (orbit.yaml unless given), tiny and fast.
  RunResult preview(const fs::path& output, std::vector<std::string> extra = {},
                    const std::string& path = examplePath("orbit.yaml")) const {
    std::vector<std::string> args = {"preview",
                                     sourceFile("scenes/demo.yaml"),
                                     path,
                                     "-o",
                                     output.string(),
                                     "--size",
                                     "64x36",
                                     "--spp",
                                     "1"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }

  // The size of the grid contactSheetLayout gives for `count` tiles of w x h in `columns`
  // columns, computed from the constants of src/plot/contact_sheet.h. The sheet is this
  // high, and this wide or as wide as its title if that is wider (see expectSheetSize).
  static std::pair<long, long> sheetSize(int count, int w, int h, int columns) {
    const char* const header = "src/plot/contact_sheet.h";
    const int margin = headerConstant(header, "kSheetMargin");
    const int gap = headerConstant(header, "kSheetGap");
    const int title = headerConstant(header, "kSheetTitleHeight");
    const int label = headerConstant(header, "kSheetLabelHeight");
    const int rows = (count + columns - 1) / columns;
    return {2 * margin + columns * (w + gap) - gap,
            2 * margin + title + rows * (h + label + gap) - gap};
  }

  static void expectSheetSize(std::pair<long, long> actual, std::pair<long, long> grid) {
    EXPECT_EQ(actual.second, grid.second);
    EXPECT_GE(actual.first, grid.first);
    EXPECT_LE(actual.first, std::max(grid.first, 3000L)) << "wider than any title of two paths";
  }

  // Frames of stderr's "preview frame F: K of N" lines, in order.
  static std::vector<int> previewedFrames(const std::string& err) {
    std::vector<int> frames;
    const std::regex line(R"(preview frame (\d+): \d+ of \d+)");
    for (auto it = std::sregex_iterator(err.begin(), err.end(), line); it != std::sregex_iterator();
         ++it)
      frames.push_back(std::stoi((*it)[1]));
    return frames;
  }
};

TEST_F(PreviewCommand, WritesAPngSheetOfTheLayoutSize) {
  const RunResult r = preview(work_ / "sheet.png", {"--count", "3", "--columns", "3"});
  ASSERT_EQ(r.status, 0) << describe(r);
  expectSheetSize(pngSize(readFile(work_ / "sheet.png")), sheetSize(3, 64, 36, 3));
  // orbit.yaml has frames 0 ... 192: the first, the middle and the last are on the sheet.
  EXPECT_EQ(previewedFrames(r.err), (std::vector<int>{0, 96, 192})) << r.err;
  EXPECT_EQ(workFiles(), std::set<std::string>{"sheet.png"});
}

TEST_F(PreviewCommand, ColumnsArrangeTheTiles) {
  ASSERT_EQ(preview(work_ / "one.png", {"--count", "3", "--columns", "1", "-q"}).status, 0);
  expectSheetSize(pngSize(readFile(work_ / "one.png")), sheetSize(3, 64, 36, 1));
  ASSERT_EQ(preview(work_ / "two.png", {"--count", "3", "--columns", "2", "-q"}).status, 0);
  expectSheetSize(pngSize(readFile(work_ / "two.png")), sheetSize(3, 64, 36, 2));
  // More columns than frames: one row of them all.
  ASSERT_EQ(preview(work_ / "ten.png", {"--count", "3", "--columns", "10", "-q"}).status, 0);
  expectSheetSize(pngSize(readFile(work_ / "ten.png")), sheetSize(3, 64, 36, 3));
}

TEST_F(PreviewCommand, DefaultColumnsGiveAWholeGrid) {
  const RunResult r = preview(work_ / "sheet.png", {"--count", "4", "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const auto size = pngSize(readFile(work_ / "sheet.png"));
  bool isAGrid = false;
  for (int columns = 1; columns <= 4; ++columns)
    isAGrid = isAGrid || (size.second == sheetSize(4, 64, 36, columns).second &&
                          size.first >= sheetSize(4, 64, 36, columns).first);
  EXPECT_TRUE(isAGrid) << size.first << "x" << size.second;
}

TEST_F(PreviewCommand, SvgAndPdfSheetsHaveTheLayoutSize) {
  // The same sheet as a PNG gives the size.
  ASSERT_EQ(preview(work_ / "sheet.png", {"--count", "3", "--columns", "3", "-q"}).status, 0);
  const auto [w, h] = pngSize(readFile(work_ / "sheet.png"));
  expectSheetSize({w, h}, sheetSize(3, 64, 36, 3));
  ASSERT_EQ(preview(work_ / "sheet.svg", {"--count", "3", "--columns", "3", "-q"}).status, 0);
  const std::string svg = readFile(work_ / "sheet.svg");
  EXPECT_TRUE(startsWith(svg, "<?xml")) << svg.substr(0, 200);
  EXPECT_TRUE(contains(svg, "width=\"" + std::to_string(w) + "px\"")) << svg.substr(0, 400);
  EXPECT_TRUE(contains(svg, "height=\"" + std::to_string(h) + "px\"")) << svg.substr(0, 400);
  EXPECT_TRUE(contains(svg, "<image")) << "the frames are embedded as images";

  ASSERT_EQ(preview(work_ / "sheet.pdf", {"--count", "3", "--columns", "3", "-q"}).status, 0);
  const std::string pdf = readFile(work_ / "sheet.pdf");
  EXPECT_TRUE(startsWith(pdf, "%PDF-"));
  const std::string end = trimmedEnd(pdf);
  EXPECT_EQ(end.substr(end.size() - 5), "%%EOF");
  EXPECT_TRUE(std::regex_search(pdf, std::regex(R"(/MediaBox\s*\[\s*0\s+0\s+)" + std::to_string(w) +
                                                R"(\s+)" + std::to_string(h) + R"(\s*\])")));
}

TEST_F(PreviewCommand, CountAboveTheFrameCountTakesEveryFrame) {
  writeFile(work_ / "short.yaml", R"(fps: 10
frames: 4
curve:
  type: bezier
  points: [[-8, -6, 2], [-2, -8, 2], [4, -6, 2.5]]
camera: {look: {at: [0, 0, 1]}}
)");
  const RunResult r = preview(work_ / "sheet.png", {"--count", "10", "--columns", "4"},
                              (work_ / "short.yaml").string());
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(previewedFrames(r.err), (std::vector<int>{0, 1, 2, 3})) << r.err;
  expectSheetSize(pngSize(readFile(work_ / "sheet.png")), sheetSize(4, 64, 36, 4));
}

TEST_F(PreviewCommand, SameCommandTwiceIsByteIdentical) {
  const std::vector<std::string> args = {"--count", "3", "--columns", "3", "-q"};
  ASSERT_EQ(preview(work_ / "one.png", args).status, 0);
  ASSERT_EQ(preview(work_ / "two.png", args).status, 0);
  const std::string one = readFile(work_ / "one.png");
  expectSheetSize(pngSize(one), sheetSize(3, 64, 36, 3));
  EXPECT_TRUE(one == readFile(work_ / "two.png"));
}

TEST_F(PreviewCommand, ThreadCountDoesNotChangeAByte) {
  ASSERT_EQ(preview(work_ / "one.png", {"--count", "3", "--threads", "1", "-q"}).status, 0);
  ASSERT_EQ(preview(work_ / "two.png", {"--count", "3", "--threads", "2", "-q"}).status, 0);
  EXPECT_TRUE(readFile(work_ / "one.png") == readFile(work_ / "two.png"));
}

// Frames large enough that the render takes a noticeable time (once, the sheet's subtitle
// held the wall-clock render time, so only renders that rounded to the same tenth of a second
// gave identical files). About a second per run.
TEST_F(PreviewCommand, ByteIdenticalEvenWhenRenderingTakesLonger) {
  const std::vector<std::string> args = {"preview",
                                         sourceFile("scenes/demo.yaml"),
                                         examplePath("orbit.yaml"),
                                         "--count",
                                         "4",
                                         "--size",
                                         "320x180",
                                         "--spp",
                                         "4",
                                         "-q",
                                         "-o"};
  std::vector<std::string> one = args, two = args;
  one.insert(one.end(), {(work_ / "one.png").string(), "--threads", "1"});
  two.insert(two.end(), {(work_ / "two.png").string(), "--threads", "2"});
  ASSERT_EQ(run(one).status, 0);
  ASSERT_EQ(run(two).status, 0);
  EXPECT_TRUE(readFile(work_ / "one.png") == readFile(work_ / "two.png"));
}

TEST_F(PreviewCommand, UnknownExtensionExitsWith2BeforeRendering) {
  const RunResult r = preview(work_ / "sheet.jpg", {"--count", "3"});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, (work_ / "sheet.jpg").string() + ": error: ")) << r.err;
  EXPECT_TRUE(contains(r.err, ".png, .svg or .pdf")) << r.err;
  EXPECT_FALSE(contains(r.err, "building the scene")) << r.err;
  EXPECT_FALSE(contains(r.err, "preview frame")) << r.err;
  EXPECT_TRUE(workFiles().empty());
  EXPECT_TRUE(temporaryFiles(work_).empty());
}

TEST_F(PreviewCommand, OutputFolderThatIsAFileExitsWith1BeforeRendering) {
  writeFile(work_ / "blocker", "");
  const RunResult r = preview(work_ / "blocker" / "sub" / "sheet.png", {"--count", "3"});
  EXPECT_EQ(r.status, 1) << describe(r);
  EXPECT_EQ(r.err, (work_ / "blocker" / "sub" / "sheet.png").string() +
                       ": error: cannot write the file: " + (work_ / "blocker").string() +
                       " is a file, not a folder\n");
  EXPECT_EQ(workFiles(), std::set<std::string>{"blocker"});
  EXPECT_TRUE(temporaryFiles(work_).empty());
}

TEST_F(PreviewCommand, PathFileErrorIsLocatedAndWritesNothing) {
  const fs::path bad = work_ / "bad.yaml";
  writeFile(bad, withUnknownKey(readFile(examplePath("orbit.yaml"))));
  const size_t lastLine = lines(readFile(bad)).size();
  const RunResult r = preview(work_ / "sheet.png", {"--count", "3"}, bad.string());
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_TRUE(contains(
      r.err, bad.string() + ":" + std::to_string(lastLine) + ":1: error: unknown key 'speeed'"))
      << r.err;
  EXPECT_FALSE(contains(r.err, "preview frame")) << r.err;
  EXPECT_EQ(workFiles(), std::set<std::string>{"bad.yaml"});
  EXPECT_TRUE(temporaryFiles(work_).empty());
}

TEST_F(PreviewCommand, BadOptionsExitWith2AndWriteNothing) {
  const std::vector<std::vector<std::string>> bad = {
      {"--count", "0"},
      {"--count", "1025"},
      {"--spp", "0"},
      {"--columns", "-1"},
  };
  for (const auto& extra : bad) {
    const RunResult r = preview(work_ / "sheet.png", extra);
    EXPECT_EQ(r.status, 2) << extra[0] << " " << extra[1] << "\n" << describe(r);
    EXPECT_FALSE(contains(r.err, "preview frame")) << r.err;
  }
  // The messages say what is wrong and what is allowed.
  EXPECT_TRUE(startsWith(preview(work_ / "sheet.png", {"--count", "x"}).err,
                         "--count: 'x' is not a whole number; give one from 1 to 1024"));
  EXPECT_TRUE(startsWith(preview(work_ / "sheet.png", {"--count", "1025"}).err,
                         "--count: 1025 is out of range; give a whole number from 1 to 1024"));
  EXPECT_TRUE(startsWith(preview(work_ / "sheet.png", {"--spp", "2.5"}).err,
                         "--spp: '2.5' is not a whole number; give one from 1 to 65536"));
  for (const std::string size : {"abc", "0x36"}) {
    const RunResult r = run({"preview", sourceFile("scenes/demo.yaml"), examplePath("orbit.yaml"),
                             "-o", (work_ / "sheet.png").string(), "--size", size});
    EXPECT_EQ(r.status, 2) << size << "\n" << describe(r);
    EXPECT_TRUE(startsWith(r.err, "--size: error: ")) << size << "\n" << r.err;
  }
  EXPECT_TRUE(workFiles().empty());
  EXPECT_TRUE(temporaryFiles(work_).empty());
}

TEST_F(PreviewCommand, TooLargeASheetExitsWith2BeforeRendering) {
  // 16 frames of 4096x4096 in 4 columns: over 16000 pixels each way.
  const RunResult r = run({"preview", sourceFile("scenes/demo.yaml"), examplePath("orbit.yaml"),
                           "-o", (work_ / "sheet.png").string(), "--size", "4096x4096", "--count",
                           "16", "--columns", "4"});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_TRUE(startsWith(r.err, "--size: error: a sheet of 16 frames")) << r.err;
  EXPECT_FALSE(contains(r.err, "building the scene")) << r.err;
  EXPECT_TRUE(workFiles().empty());
}

TEST_F(PreviewCommand, HelpListsTheOptions) {
  const RunResult r = run({"preview", "--help"});
  EXPECT_EQ(r.status, 0) << describe(r);
  const std::string help = r.out + r.err;
  for (const std::string option :
       {"--count", "--size", "--spp", "--bounces", "--columns", "--threads", "--quiet"})
    EXPECT_TRUE(contains(help, option)) << option << " missing from\n" << help;
}

}  // namespace
