#pragma once

// The subcommands of `flypath`. Each registers its options on the CLI and runs as the CLI's
// callback; errors leave as flypath::Error for main() to print.

#include <vector>

#include <CLI/CLI.hpp>

namespace flypath::app {

void registerSampleCommand(CLI::App& app);
void registerCheckCommand(CLI::App& app);
void registerTessellateCommand(CLI::App& app);
void registerRenderCommand(CLI::App& app);
void registerPlotCommand(CLI::App& app);
void registerPreviewCommand(CLI::App& app);

// The frames a contact sheet of `count` shows out of frameCount: all of them if count >=
// frameCount, else round(i (frameCount-1) / (count-1)) for i = 0 ... count-1 (the first and
// the last frame among them), or the middle frame for a count of 1.
std::vector<int> previewFrames(int frameCount, int count);

}  // namespace flypath::app
