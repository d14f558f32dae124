#pragma once
// Drawing one gnuplot figure beside its script (SPEC §6: figures are kept as NAME.gp with the
// NAME.svg and NAME.png it renders, so `cd DIR && gnuplot NAME.gp` redraws them).
//
// A script made with render_lines() picks its output names itself (svg_out, png_out, which
// `gnuplot -e` may set first) and draws the figure twice: into the SVG, then into the PNG
// (pngcairo when gnuplot has it, else png). render_figure() runs such a script in its directory.

#include <filesystem>
#include <string>
#include <string_view>

namespace griplab::experiments {

/// The gnuplot the build found (GRIPLAB_GNUPLOT) if it is executable, else the first
/// `gnuplot` on PATH, else an empty path.
[[nodiscard]] std::filesystem::path find_gnuplot();

/// Whether `gnuplot` names an executable file (false for an empty path).
[[nodiscard]] bool can_run_gnuplot(const std::filesystem::path& gnuplot);

/// `text` as a gnuplot double-quoted string literal (quotes and backslashes escaped, line
/// breaks turned into spaces).
[[nodiscard]] std::string gnuplot_string(std::string_view text);

/// The end of a script that draws `plot` (gnuplot commands: one `plot`, or a whole
/// `set multiplot ... unset multiplot`) at width_px x height_px into NAME.svg and NAME.png.
/// `plot` is written out once per terminal, so it must set every setting it changes between
/// its panels.
[[nodiscard]] std::string render_lines(const std::string& name, const std::string& plot,
                                       int width_px, int height_px);

/// Runs `gnuplot NAME.gp` in `dir`, rendering to temporary names that are renamed into place
/// only on success (gnuplot's output is kept in NAME.log on failure). Returns an empty string
/// on success, else one line saying what went wrong.
[[nodiscard]] std::string render_figure(const std::filesystem::path& gnuplot,
                                        const std::filesystem::path& dir, const std::string& name);

/// A figure drawn by draw_figure: its SVG, or why there is none.
struct DrawnFigure {
  std::filesystem::path svg;  ///< DIR/NAME.svg; empty if it was not drawn
  std::string note;           ///< empty when drawn
};

/// render_figure when `gnuplot` can run; else a note that only the script NAME.gp was written.
[[nodiscard]] DrawnFigure draw_figure(const std::filesystem::path& gnuplot, const std::filesystem::path& dir,
                                      const std::string& name);

}  // namespace griplab::experiments
