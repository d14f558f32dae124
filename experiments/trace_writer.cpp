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

namespace {

void create_trace_directory(const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw InputError(file.parent_path().string() + ": cannot write the trace directory");
}

/// One line of comma-separated numbers, built without allocating once it has grown.
class CsvLine final {
 public:
  void start(double t_s, const char* phase) {
    text_.clear();
    append_number(text_, t_s);
    text_ += ',';
    text_ += phase;
  }
  void field(double x) {
    text_ += ',';
    append_number(text_, x);
  }
  [[nodiscard]] const std::string& end() {
    text_ += '\n';
    return text_;
  }

 private:
  std::string text_;
};

}  // namespace

std::vector<std::string> hand_trace_columns(const engine::HandModel& hand) {
  std::vector<std::string> c = {"t_s", "phase", "wrist_fx_N", "wrist_fy_N", "wrist_fz_N",
                                "wrist_tx_Nm", "wrist_ty_Nm", "wrist_tz_Nm"};
  for (const engine::FingerSpec& f : hand.card.fingers) {
    for (const char* q : {"_normal_N", "_shear_x_N", "_shear_y_N", "_ideal_normal_N", "_target_normal_N"}) {
      c.push_back(f.name + q);
    }
  }
  for (const engine::JointDescription& j : hand.robot.joints) {
    if (j.moves()) c.push_back("q" + j.name + "_rad");
  }
  for (const engine::JointDescription& j : hand.robot.joints) {
    if (j.moves()) c.push_back("tau" + j.name + "_Nm");
  }
  for (const char* x : {"policy_mu", "policy_load_z_N", "object_x_m", "object_y_m", "object_z_m", "hand_z_m", "slip_mm",
                        "policy_grasp_size_m", "policy_normal_low_N", "policy_normal_high_N", "policy_normal_N",
                        "policy_tangential_N"}) {
    c.emplace_back(x);
  }
  return c;
}

TrialRow write_hand_trace_csv(const Experiment& experiment, std::uint64_t trial,
                              const engine::HandModel& hand, const std::filesystem::path& file) {
  create_trace_directory(file);
  AtomicFile out(file);
  const std::vector<std::string> columns = hand_trace_columns(hand);
  std::string header;
  for (const std::string& c : columns) header += (header.empty() ? "" : ",") + c;
  out.stream() << header << '\n';
  CsvLine line;
  const auto write = [&](const HandTraceSample& s) {
    line.start(s.t_s, s.phase);
    for (int i = 0; i < 3; ++i) line.field(s.wrist.f_S[i]);
    for (int i = 0; i < 3; ++i) line.field(s.wrist.tau_S[i]);
    for (std::size_t f = 0; f < s.tactile.size(); ++f) {
      line.field(s.tactile[f].normal_N);
      line.field(s.tactile[f].shear_P.x());
      line.field(s.tactile[f].shear_P.y());
      line.field(s.ideal_normal_N[f]);
      line.field(s.target_normal_N[f]);
    }
    for (Eigen::Index j = 0; j < s.q.size(); ++j) line.field(s.q[j]);
    for (Eigen::Index j = 0; j < s.servo_effort.size(); ++j) line.field(s.servo_effort[j]);
    line.field(s.estimate.mu);
    line.field(s.estimate.load_W.z());
    for (int i = 0; i < 3; ++i) line.field(s.object_p_W[i]);
    line.field(s.hand_p_W.z());
    line.field(s.slip_mm);
    for (const double x : {s.estimate.grasp_size_m, s.estimate.normal_low_N, s.estimate.normal_high_N,
                           s.estimate.normal_N, s.estimate.tangential_N}) {
      line.field(x);
    }
    out.stream() << line.end();
  };
  TrialRow row = experiment.run_traced(trial, {}, write);
  out.commit();
  return row;
}

TrialRow write_trace_csv(const Experiment& experiment, std::uint64_t trial,
                         const std::filesystem::path& file) {
  check_trace_trial(experiment, trial);
  if (const auto hand = experiment.resolve(trial).hand_model) {
    return write_hand_trace_csv(experiment, trial, *hand, file);
  }
  create_trace_directory(file);
  AtomicFile out(file);
  std::string line;
  for (std::size_t i = 0; i < kTraceColumns.size(); ++i) {
    line += i == 0 ? "" : ",";
    line += kTraceColumns[i];
  }
  out.stream() << line << '\n';
  CsvLine csv;
  TrialRow row = experiment.run_traced(trial, [&](const TraceSample& s) {
    csv.start(s.t_s, s.phase);
    for (int i = 0; i < 3; ++i) csv.field(s.wrist_f_S[i]);
    for (int i = 0; i < 3; ++i) csv.field(s.wrist_tau_S[i]);
    csv.field(s.load_N);
    csv.field(s.desired_grip_N);
    csv.field(s.actuator_N);
    for (int p = 0; p < 2; ++p) {
      csv.field(s.pad_normal_N[p]);
      csv.field(s.pad_shear_P[p].x());
      csv.field(s.pad_shear_P[p].y());
    }
    csv.field(s.ideal_pad_normal_N[0]);
    csv.field(s.ideal_pad_normal_N[1]);
    for (int i = 0; i < 3; ++i) csv.field(s.object_p_W[i]);
    csv.field(s.hand_p_W.z());
    csv.field(s.slip_mm);
    out.stream() << csv.end();
  });
  out.commit();
  return row;
}

namespace {

/// Each fingertip's measured normal force against time and, under a hand policy, its target
/// (dashed, the same colour).
std::string hand_trace_plot(const engine::HandModel& hand, bool with_targets) {
  const std::vector<std::string> columns = hand_trace_columns(hand);
  const auto column = [&](const std::string& name) {
    return std::to_string(std::find(columns.begin(), columns.end(), name) - columns.begin() + 1);
  };
  std::string plot = "plot ";
  int colour = 1;
  for (const engine::FingerSpec& f : hand.card.fingers) {
    const std::string lc = " lc " + std::to_string(colour++);
    plot += std::string(plot.size() > 5 ? ", \\\n     " : "") + "'trace.csv' using 1:" +
            column(f.name + "_normal_N") + " with lines lw 2" + lc + " title '" + f.name + " normal (measured)'";
    if (with_targets) {
      plot += ", \\\n     '' using 1:" + column(f.name + "_target_normal_N") + " with lines dt 2" + lc +
              " title '" + f.name + " target'";
    }
  }
  return plot + "\n";
}

}  // namespace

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
  const auto hand = experiment.resolve(trial).hand_model;
  const std::string plot = hand ? hand_trace_plot(*hand, experiment.resolve(trial).policy_name != kPrecomputedSqueeze) :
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
  const DrawnFigure drawn = draw_figure(find_gnuplot(), dir, "trace");
  r.figure = drawn.svg;
  r.note = drawn.note;
  return r;
}

}  // namespace griplab::experiments
