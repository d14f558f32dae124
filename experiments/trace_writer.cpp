#include "experiments/trace_writer.h"

#include "engine/input_error.h"
#include "experiments/gnuplot_figure.h"
#include "experiments/number_format.h"
#include "experiments/report_writers.h"

#include <algorithm>
#include <stdexcept>

namespace griplab::experiments {

int trace_column(std::string_view name) {
  const auto it = std::find(kTraceColumns.begin(), kTraceColumns.end(), name);
  if (it == kTraceColumns.end()) throw std::logic_error("no trace column " + std::string(name));
  return static_cast<int>(it - kTraceColumns.begin()) + 1;
}

void check_trace_trial(const Experiment& experiment, std::uint64_t trial) {
  if (trial < experiment.trial_count()) return;
  throw InputError("--trial " + std::to_string(trial) + ": the experiment has " +
                   std::to_string(experiment.trial_count()) + " trials (0 to " +
                   std::to_string(experiment.trial_count() - 1) + ")");
}

TrialRow write_trace_csv(const Experiment& experiment, std::uint64_t trial,
                         const std::filesystem::path& file) {
  check_trace_trial(experiment, trial);
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw InputError(file.parent_path().string() + ": cannot write the trace directory");
  AtomicFile out(file);
  std::string line;
  for (std::size_t i = 0; i < kTraceColumns.size(); ++i) {
    line += i == 0 ? "" : ",";
    line += kTraceColumns[i];
  }
  out.stream() << line << '\n';
  const auto field = [&](double x) {
    line += ',';
    append_number(line, x);
  };
  TrialRow row = experiment.run_traced(trial, [&](const TraceSample& s) {
    line.clear();
    append_number(line, s.t_s);
    line += ',';
    line += s.phase;
    for (int i = 0; i < 3; ++i) field(s.wrist_f_S[i]);
    for (int i = 0; i < 3; ++i) field(s.wrist_tau_S[i]);
    field(s.load_N);
    field(s.desired_grip_N);
    field(s.actuator_N);
    for (int p = 0; p < 2; ++p) {
      field(s.pad_normal_N[p]);
      field(s.pad_shear_P[p].x());
      field(s.pad_shear_P[p].y());
    }
    field(s.ideal_pad_normal_N[0]);
    field(s.ideal_pad_normal_N[1]);
    for (int i = 0; i < 3; ++i) field(s.object_p_W[i]);
    field(s.hand_p_W.z());
    field(s.slip_mm);
    line += '\n';
    out.stream() << line;
  });
  out.commit();
  return row;
}

TraceResult write_trace(const Experiment& experiment, std::uint64_t trial,
                        const std::filesystem::path& dir) {
  TraceResult r;
  r.csv = dir / "trace.csv";
  r.row = write_trace_csv(experiment, trial, r.csv);

  const auto using_column = [](std::string_view name) {
    return "using 1:" + std::to_string(trace_column(name));
  };
  const std::string title = experiment.name() + " trial " + std::to_string(trial) + ": " +
                            std::string(engine::to_string(r.row.outcome));
  const std::string plot =
      "plot 'trace.csv' " + using_column("load_N") +
      " with lines lw 2 title 'wrist load F_L', \\\n     '' " + using_column("desired_grip_N") +
      " with lines lw 2 title 'desired grip F_GP', \\\n     '' " + using_column("pad0_normal_N") +
      " with lines title 'pad 0 normal (measured)', \\\n     '' " + using_column("pad1_normal_N") +
      " with lines title 'pad 1 normal (measured)'\n";
  const std::string script = "# griplab trace of " + title + "\n" +
                             "set datafile separator ','\nset key top left\nset grid\n" +
                             "set xlabel 'time [s]'\nset ylabel 'force [N]'\n" +
                             "set title " + gnuplot_string(title) + "\n" +
                             render_lines("trace", plot, 1000, 600);
  write_file_atomically(dir / "trace.gp", script);
  const std::filesystem::path gnuplot = find_gnuplot();
  if (gnuplot.empty()) {  // find_gnuplot returns a runnable gnuplot or nothing
    r.note = "gnuplot not found: wrote trace.gp only";
    return r;
  }
  r.note = render_figure(gnuplot, dir, "trace");
  if (r.note.empty()) r.figure = dir / "trace.svg";
  return r;
}

}  // namespace griplab::experiments
