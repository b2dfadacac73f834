#include "dem/specimen/rest.h"

#include "common/csv_table.h"
#include "common/errors.h"
#include "dem/dem_output.h"
#include "dem/dem_solver.h"
#include "dem/series_file.h"
#include "dem/specimen/builder.h"
#include "dem/specimen/cached_inputs.h"
#include "dem/specimen/measurement.h"
#include "dem/stepping_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace torshear::dem
{
  namespace
  {
    /** The data rows of a CSV table (common/csv_table.h), as numbers. */
    std::vector<std::vector<double>> data_rows(const std::string &file)
    {
      std::vector<std::vector<double>> rows;
      if (!std::filesystem::exists(file))
        return rows;
      const CsvTable table = CsvTable::read(file);
      for (std::size_t r = 0; r < table.n_rows(); ++r)
        {
          rows.emplace_back();
          for (std::size_t c = 0; c < table.columns().size(); ++c)
            rows.back().push_back(table.number(r, c));
        }
      return rows;
    }
  } // namespace

  RestMonitor::RestMonitor(const std::string &csv_file,
                           const ParticleArrays &start, const double height,
                           const double radius, const unsigned int soil_type,
                           const RestSettings &settings,
                           const double start_time, const double resume_time)
    : s_(settings)
    , height_(height)
    , radius_(radius)
    , soil_type_(soil_type)
  {
    if (!(s_.window > 0.0) || !(s_.drift_limit > 0.0))
      throw InputError("the rest's window (" + std::to_string(s_.window) +
                       " s) and drift limit (" +
                       std::to_string(s_.drift_limit) + " rad) must be > 0.");
    positions_by_id(start, x_start_, y_start_, z_start_);
    previous_.assign(s_.strips, 0.0);
    next_check_ = start_time + s_.window;
    std::ostringstream header;
    header << "# the rest before the test: every " << s_.window
           << " s (one period of the first amplitude) the largest change "
              "of a strip's twist over the window [rad], the limit "
              "(tolerance x the first amplitude's top twist) [rad] and the "
              "twist of each of "
           << s_.strips << " strips of soil (r > 0.2 R) over H = " << height
           << " m from the start of the rest at t = " << start_time
           << " s [rad]\ntime,max_drift,limit";
    for (unsigned int j = 0; j < s_.strips; ++j)
      header << ",twist_" << j;
    header << '\n';
    const bool restart = resume_time > 0.0;
    open_series(csv_, csv_file, header.str(), restart, resume_time);
    std::ostringstream strips_header;
    strips_header << "# twist of each of " << s_.strips
                  << " strips of soil (r > 0.2 R) over H = " << height
                  << " m from the start of the rest at t = " << start_time
                  << " s, every " << s_.record_interval << " s [rad]\ntime";
    for (unsigned int j = 0; j < s_.strips; ++j)
      strips_header << ",twist_" << j;
    strips_header << '\n';
    const std::string strips_file =
      (std::filesystem::path(csv_file).parent_path() / "strip_twist.csv")
        .string();
    open_series(strips_, strips_file, strips_header.str(), restart,
                resume_time);
    next_record_ =
      restart ?
        start_time +
          (std::floor((resume_time - start_time) / s_.record_interval + 1e-9) +
           1) *
            s_.record_interval :
        start_time;
    if (restart)
      {
        csv_.close();
        const auto rows = data_rows(csv_file);
        if (!rows.empty() && rows.back().size() == 3 + s_.strips)
          {
            previous_.assign(rows.back().begin() + 3, rows.back().end());
            next_check_ = rows.back()[0] + s_.window;
          }
        else // no window finished before the stop: the first starts again
          next_check_ = resume_time + s_.window;
        csv_.open(csv_file, std::ios::app);
        csv_.precision(12);
      }
  }

  bool RestMonitor::observe(const DemSolver &solver)
  {
    const bool record = solver.time() >= next_record_ * (1.0 - 1e-12);
    const bool check = solver.time() >= next_check_ * (1.0 - 1e-12);
    if (!record && !check)
      return false;
    const auto tw =
      strip_twist(solver.particles(), x_start_, y_start_, 0.0, height_,
                  s_.strips, 0.2 * radius_, static_cast<int>(soil_type_),
                  s_.lagrangian_strips ? z_start_ : no_z_,
                  s_.strip_outlier_cut);
    if (record)
      {
        strips_ << solver.time();
        for (const double v : tw.twist)
          strips_ << ',' << v;
        strips_ << '\n';
        strips_.flush();
        next_record_ += s_.record_interval;
      }
    if (!check)
      return false;
    double drift = 0.0;
    for (unsigned int j = 0; j < s_.strips; ++j)
      drift = std::max(drift, std::abs(tw.twist[j] - previous_[j]));
    csv_ << solver.time() << ',' << drift << ',' << s_.drift_limit;
    for (const double v : tw.twist)
      csv_ << ',' << v;
    csv_ << '\n';
    csv_.flush();
    previous_ = tw.twist;
    next_check_ += s_.window;
    return drift <= s_.drift_limit;
  }

  RestOutcome read_rest_outcome(const std::string &csv_file)
  {
    const auto rows = data_rows(csv_file);
    if (rows.empty() || rows.back().size() < 3)
      throw InputError(csv_file + " has no finished window of the rest.");
    std::ifstream in(csv_file);
    std::string first;
    std::getline(in, first);
    RestOutcome o;
    // "... from the start of the rest at t = <t> s [rad]"
    const auto at = first.rfind("at t = ");
    o.start_time = at == std::string::npos ?
                     NAN :
                     std::strtod(first.c_str() + at + 7, nullptr);
    o.end_time = rows.back()[0];
    o.windows = static_cast<unsigned int>(rows.size());
    o.drift = rows.back()[1];
    o.limit = rows.back()[2];
    o.at_rest = o.drift <= o.limit;
    return o;
  }

  std::string run_rest_stage(const SpecimenBuilder &builder,
                             const std::string &specimen,
                             const RestSettings &settings, const bool resume,
                             const InputsRecord &record, std::ostream &log)
  {
    namespace fs = std::filesystem;
    ParticleArrays confined;
    double t0 = 0.0;
    read_checkpoint_particles(specimen, confined, t0);
    // the cap held at the angle it has: a schedule of amplitude 0
    auto st = builder.twist_stage(confined, {{{t0, 0.0, 1.0}}},
                                  t0 + settings.max_time, "rest");
    if (st.parameters.motion_groups.size() > 2) // the tethered membrane
      st.parameters.motion_groups[2].motion.tether_tangential_drag =
        settings.membrane_tangential_drag;
    const std::string dir = st.parameters.output_directory;
    const std::string out = fs::path(dir).parent_path().string();
    const std::string rested = out + "/rest.h5";
    const std::string remedy =
      "Run the test again without --resume, or change the entries back.";
    if (resume && fs::exists(rested))
      {
        require_same_inputs(rested, record, remedy);
        log << "rest: " << rested << " (finished before)\n";
        return rested;
      }
    const std::string running = dir + "/checkpoint.h5";
    const bool restart = resume && fs::exists(running);
    if (!restart)
      {
        // a new rest: nothing of an earlier one may be taken for it
        fs::remove(rested);
        fs::remove(running);
      }
    DemSolver solver(st.parameters, &st.initial);
    solver.set_inputs_record(record.text());
    if (restart)
      require_same_inputs(running, record, remedy);
    solver.load_checkpoint(restart ? running : specimen);
    require_membrane_model(builder, settings.attach_membrane);
    if (settings.attach_membrane)
      settings.attach_membrane(builder, confined, solver);
    log << "rest before the test: until no strip turns by more than "
        << settings.drift_limit << " rad in " << settings.window
        << " s, at most " << settings.max_time << " s"
        << (restart ?
              ", resumed at t = " + std::to_string(solver.time()) + " s" :
              std::string())
        << '\n';
    fs::create_directories(dir);
    DemOutput output(solver, dir, restart);
    RestMonitor monitor(dir + "/rest.csv", confined,
                        builder.cap_bottom(confined), builder.radius(),
                        builder.soil_type(), settings, t0,
                        restart ? solver.time() : 0.0);
    SteppingLoop loop;
    loop.phase = "rest";
    loop.end_time = t0 + settings.max_time;
    loop.checkpoint_file = running;
    loop.restart = restart;
    loop.stop = [&](const DemSolver &s) { return monitor.observe(s); };
    run_stepping_loop(solver, st.parameters, output, loop, log);
    // the state first under a temporary name: a kill while writing leaves
    // no rest.h5 that looks finished
    solver.save_checkpoint(rested + ".part");
    fs::rename(rested + ".part", rested);
    output.write_final(solver);
    const auto o = read_rest_outcome(dir + "/rest.csv");
    log << "rest: " << o.end_time - t0 << " s, " << o.windows
        << " windows; largest strip drift of the last " << o.drift
        << " rad (limit " << o.limit
        << "): " << (o.at_rest ? "at rest" : "NOT at rest by the max time")
        << '\n';
    return rested;
  }
} // namespace torshear::dem
