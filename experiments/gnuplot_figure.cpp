#include "experiments/gnuplot_figure.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>

namespace griplab::experiments {

namespace fs = std::filesystem;

bool can_run_gnuplot(const fs::path& gnuplot) {
  return !gnuplot.empty() && access(gnuplot.c_str(), X_OK) == 0 && !fs::is_directory(gnuplot);
}

fs::path find_gnuplot() {
#ifdef GRIPLAB_GNUPLOT
  if (can_run_gnuplot(GRIPLAB_GNUPLOT)) return GRIPLAB_GNUPLOT;
#endif
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir) / "gnuplot";
    if (!dir.empty() && can_run_gnuplot(candidate)) return candidate;
  }
  return {};
}

std::string gnuplot_string(std::string_view text) {
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += (ch == '\n' || ch == '\r') ? ' ' : ch;
  }
  return out + "\"";
}

std::string render_lines(const std::string& name, const std::string& plot, int width_px,
                         int height_px) {
  const std::string size = std::to_string(width_px) + "," + std::to_string(height_px);
  std::string s;
  s += "if (!exists(\"svg_out\")) svg_out = " + gnuplot_string(name + ".svg") + "\n";
  s += "if (!exists(\"png_out\")) png_out = " + gnuplot_string(name + ".png") + "\n";
  s += "set terminal svg size " + size + " dynamic font \"sans,11\"\n";
  s += "set termoption noenhanced\n";
  s += "set output svg_out\n";
  s += plot;
  s += "set output\n";
  s += "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n";
  s += "  set terminal pngcairo size " + size + " font \"sans,10\"\n";
  s += "} else {\n";
  s += "  set terminal png size " + size + "\n";
  s += "}\n";
  s += "set termoption noenhanced\n";
  s += "set output png_out\n";
  // Drawn again rather than `replot`, which repeats only the last panel of a multiplot.
  s += plot;
  s += "set output\n";
  return s;
}

std::string render_figure(const fs::path& gnuplot, const fs::path& dir, const std::string& name) {
  const std::string svg_part = name + ".svg.part";
  const std::string png_part = name + ".png.part";
  const std::string outputs = "svg_out='" + svg_part + "'; png_out='" + png_part + "'";
  const std::string script = name + ".gp";
  const std::string log = name + ".log";
  const pid_t pid = fork();
  if (pid < 0) return "cannot start gnuplot";
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    if (chdir(dir.c_str()) != 0) _exit(126);
    const int null_in = ::open("/dev/null", O_RDONLY);
    const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (null_in >= 0) dup2(null_in, STDIN_FILENO);
    if (log_fd >= 0) {
      dup2(log_fd, STDOUT_FILENO);
      dup2(log_fd, STDERR_FILENO);
    }
    const char* argv[] = {"gnuplot", "-e", outputs.c_str(), script.c_str(), nullptr};
    execv(gnuplot.c_str(), const_cast<char* const*>(argv));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return "cannot wait for gnuplot";
  }
  std::error_code error;
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(dir / svg_part) &&
                  fs::exists(dir / png_part);
  if (!ok) {
    fs::remove(dir / svg_part, error);
    fs::remove(dir / png_part, error);
    return "gnuplot failed on " + (dir / script).string() + " (see " + (dir / log).string() + ")";
  }
  fs::rename(dir / svg_part, dir / (name + ".svg"), error);
  if (!error) fs::rename(dir / png_part, dir / (name + ".png"), error);
  if (error) return "cannot rename the figures of " + name + ": " + error.message();
  fs::remove(dir / log, error);
  return {};
}

DrawnFigure draw_figure(const std::filesystem::path& gnuplot, const std::filesystem::path& dir,
                        const std::string& name) {
  if (!can_run_gnuplot(gnuplot)) return {{}, "gnuplot not found: wrote " + name + ".gp only"};
  DrawnFigure drawn{{}, render_figure(gnuplot, dir, name)};
  if (drawn.note.empty()) drawn.svg = dir / (name + ".svg");
  return drawn;
}

}  // namespace griplab::experiments
