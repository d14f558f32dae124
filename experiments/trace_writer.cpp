#include "experiments/trace_writer.h"

#include "engine/input_error.h"
#include "experiments/number_format.h"
#include "experiments/plots.h"
#include "experiments/report_writers.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace griplab::experiments {

TraceResult write_trace(const Experiment& experiment, std::uint64_t trial,
                        const std::filesystem::path& dir) {
  if (trial >= experiment.trial_count()) {
    throw InputError("--trial " + std::to_string(trial) + ": the experiment has " +
                     std::to_string(experiment.trial_count()) + " trials (0 to " +
                     std::to_string(experiment.trial_count() - 1) + ")");
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  TraceResult r;
  r.csv = dir / "trace.csv";
  const std::filesystem::path tmp = dir / "trace.csv.tmp";
  std::ofstream out(tmp);
  if (ec || !out) throw InputError(dir.string() + ": cannot write the trace directory");
  out << "t_s,phase,wrist_fx_N,wrist_fy_N,wrist_fz_N,wrist_tx_Nm,wrist_ty_Nm,wrist_tz_Nm,load_N,"
         "desired_grip_N,actuator_N,pad0_normal_N,pad0_shear_x_N,pad0_shear_y_N,pad1_normal_N,"
         "pad1_shear_x_N,pad1_shear_y_N,pad0_ideal_normal_N,pad1_ideal_normal_N,object_x_m,"
         "object_y_m,object_z_m,hand_z_m,slip_mm\n";
  std::string line;
  const auto field = [&](double x) {
    line += ',';
    append_number(line, x);
  };
  r.row = experiment.run_traced(trial, [&](const TraceSample& s) {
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
    out << line;
  });
  out.close();
  std::filesystem::rename(tmp, r.csv);

  std::ostringstream gp;
  gp << "# griplab trace of " << experiment.name() << " trial " << trial << " ("
     << engine::to_string(r.row.outcome) << ")\n"
     << "set datafile separator ','\nset key top left\nset grid\n"
     << "set xlabel 'time [s]'\nset ylabel 'force [N]'\n"
     << "set title '" << experiment.name() << " trial " << trial << ": "
     << engine::to_string(r.row.outcome) << "'\n"
     << "plot 'trace.csv' using 1:9 with lines lw 2 title 'wrist load F_L', \\\n"
     << "     '' using 1:10 with lines lw 2 title 'desired grip F_{GP}', \\\n"
     << "     '' using 1:12 with lines title 'pad 0 normal (measured)', \\\n"
     << "     '' using 1:15 with lines title 'pad 1 normal (measured)'\n";
  const std::string plot = gp.str();
  write_file_atomically(dir / "trace.gp", plot);
  const std::filesystem::path gnuplot = find_gnuplot();
  if (gnuplot.empty()) {
    r.note = "gnuplot not found: wrote trace.gp only";
    return r;
  }
  for (const auto& [term, ext] : {std::pair{"svg size 1000,600", "svg"},
                                  std::pair{"pngcairo size 1000,600", "png"}}) {
    std::ostringstream cmd;
    cmd << "cd '" << dir.string() << "' && '" << gnuplot.string() << "' -e \"set terminal "
        << term << "; set output 'trace." << ext << "'\" trace.gp > trace.log 2>&1";
    if (std::system(cmd.str().c_str()) != 0) r.note = "gnuplot failed: see " + (dir / "trace.log").string();
  }
  r.figure = dir / "trace.svg";
  return r;
}

}  // namespace griplab::experiments
