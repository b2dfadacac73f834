#include "common/errors.h"
#include "coupling/gap/run_stages.h"

#include <cmath>
#include <vector>

namespace torshear::gap::internal
{
  namespace
  {
    /** Which of the screening case's amplitudes the twins hold out. */
    std::vector<bool> twin_heldout(const GapParameters &gp,
                                   const coupling::TorsionCase &screening)
    {
      const auto &amps = screening.test.amplitudes_percent;
      std::vector<bool> heldout(amps.size(), false);
      for (const double a : gp.twin_heldout_amplitudes)
        {
          bool found = false;
          for (std::size_t i = 0; i < amps.size(); ++i)
            if (std::abs(amps[i] - a) <= 1e-6 * a)
              found = heldout[i] = true;
          if (!found)
            throw InputError(
              "'gap diagnosis/twin held-out amplitudes': " + std::to_string(a) +
              " % is not an amplitude of the screening case.");
        }
      return heldout;
    }

    /** Every candidate planted in turn (run at each confinement), the null. */
    void plant_twin_cases(const GapParameters &gp, GapModels &models,
                          std::ostream &log, GapResults &results)
    {
      for (const auto &e : results.catalogue)
        {
          TwinCase tc;
          tc.planted = e.name;
          tc.value =
            planted_value(e, gp.twin_planted_fraction, gp.twin_planted_from);
          log << "[gap] twin: " << e.name << " planted" << std::endl;
          tc.truth = models.screening->curve({{e.name, tc.value}});
          for (auto &m : models.confined)
            tc.other_truths.push_back(m->curve({{e.name, tc.value}}));
          results.twin_cases.push_back(tc);
        }
      TwinCase null;
      null.truth = results.screening_baseline;
      for (const auto &L : results.twin_conditions)
        null.other_truths.push_back(L.baseline);
      results.twin_cases.push_back(null);
    }

    /**
     * Each other confinement's floors: its own emulation error ('twin
     * confinement floor = own') or the first's.
     */
    std::vector<FitNoise> condition_floors(const GapParameters &gp,
                                           const FitNoise &fit_noise,
                                           std::ostream &log,
                                           GapResults &results)
    {
      const bool own = gp.twin_confinement_floor == ConfinementFloor::own &&
                       results.twin_floor_from_emulation;
      std::vector<FitNoise> floors;
      for (std::size_t k = 0; k < results.twin_conditions.size(); ++k)
        {
          const bool measured =
            !results.twin_condition_errors[k].left_out.empty();
          results.twin_condition_noise.push_back(
            own && measured ?
              twin_noise_floor(results.noise,
                               results.twin_condition_errors[k]) :
              results.twin_noise);
          if (own && !measured)
            log << "[gap] " << results.twin_conditions[k].model
                << ": no emulation "
                << "error measured; its fits divide by the first confinement's "
                << "floor" << std::endl;
        }
      for (const auto &n : results.twin_condition_noise)
        floors.push_back({n, results.twin_drawn, fit_noise.by_level});
      return floors;
    }

    /** What the fitting amplitudes can tell, before any noise is drawn. */
    void identify_twins(const GapParameters &gp,
                        const std::vector<const ResponseLibrary *> &libraries,
                        const FitNoise &fit_noise,
                        const std::vector<const FitNoise *> &floors,
                        std::ostream &log, GapResults &results)
    {
      for (const auto &tc : results.twin_cases)
        {
          results.identifiability.push_back(
            identifiability(libraries, gp.candidates, tc, fit_noise,
                            results.twin_drawn, results.bands,
                            results.twin_heldout, floors));
          const auto &id = results.identifiability.back();
          log << "[gap] identifiability: " << tc.planted << " detected with p "
              << id.p_detect;
          if (!id.rivals.empty())
            log << ", nearest rival " << id.nearest().effect << " (delta chi2 "
                << id.nearest().delta << ")";
          log << std::endl;
        }
    }

    /**
     * Every planted case under several noise draws: the confusion matrix
     * counts draws, so one lucky or unlucky draw does not decide.
     */
    void draw_twins(const GapParameters &gp,
                    const std::vector<const ResponseLibrary *> &libraries,
                    const FitNoise &fit_noise,
                    const std::vector<const FitNoise *> &floors,
                    std::ostream &log, GapResults &results)
    {
      for (unsigned int r = 0; r < gp.twin_noise_draws; ++r)
        for (std::size_t k = 0; k < results.twin_cases.size(); ++k)
          {
            const unsigned int seed =
              gp.twin_noise_seed + 1000u * r + static_cast<unsigned int>(k);
            results.twins.push_back(
              run_twin(libraries, gp.candidates, results.twin_cases[k],
                       fit_noise, results.twin_drawn, results.bands,
                       results.twin_heldout, seed, floors));
            results.twins.back().noise_seed = seed;
          }
      results.confusion = confusion_matrix(gp.candidates, results.twins);
      log << "[gap] twins: planted effect first in "
          << results.confusion.n_correct << " of " << results.confusion.n_twins
          << "; null twin reports a gap "
          << "in " << results.confusion.n_null_gap << " of "
          << results.confusion.n_null << " draws" << std::endl;
    }
  } // namespace

  void set_twin_floors(const GapParameters &gp, std::ostream &log,
                       GapResults &results)
  {
    results.twin_floor_from_emulation =
      gp.twin_model_noise == TwinModelNoise::emulation_error &&
      !results.emulation.left_out.empty();
    if (results.twin_floor_from_emulation)
      results.twin_noise = twin_noise_floor(results.noise, results.emulation);
    results.twin_drawn = gp.twin_drawn_noise == TwinDrawnNoise::lab_spread ?
                           lab_spread(results.twin_noise) :
                           results.twin_noise;
    log << "[gap] emulation error, leave-one-out over "
        << results.emulation.left_out.size() << " screening runs: ln G0 "
        << results.emulation.log_g0 << ", ln(G/G0)";
    for (const double x : results.emulation.shape)
      log << ' ' << x;
    log << ", D";
    for (const double d : results.emulation.damping)
      log << ' ' << d;
    log << " pp; the twins' floor: lab and "
        << (results.twin_floor_from_emulation ?
              "emulation error" :
              "model scatter (cycles, packings)")
        << (gp.twin_model_noise == TwinModelNoise::emulation_error &&
                !results.twin_floor_from_emulation ?
              " (no DEM response has values on both sides of another)" :
              "")
        << "; drawn on the truths: "
        << (gp.twin_drawn_noise == TwinDrawnNoise::lab_spread ?
              "the lab's spread" :
              "the twins' floor")
        << std::endl;
  }

  void run_twins(const GapParameters &gp,
                 const coupling::TorsionCase &screening, GapModels &models,
                 std::ostream &log, GapResults &results)
  {
    results.twin_heldout = twin_heldout(gp, screening);
    plant_twin_cases(gp, models, log, results);
    // the fitting data's conditions: this confinement, then the others
    std::vector<const ResponseLibrary *> libraries{&results.screening};
    for (const auto &L : results.twin_conditions)
      libraries.push_back(&L);
    // each fit's floor: exact fits (measurement-level effects on the
    // truth's own baseline run) miss the truth by the drawn noise alone
    const FitNoise fit_noise{results.twin_noise, results.twin_drawn,
                             gp.twin_fit_noise == FitFloor::by_level};
    const std::vector<FitNoise> others =
      condition_floors(gp, fit_noise, log, results);
    std::vector<const FitNoise *> floors;
    if (!results.twin_conditions.empty())
      {
        floors.push_back(&fit_noise);
        for (const auto &n : others)
          floors.push_back(&n);
      }
    identify_twins(gp, libraries, fit_noise, floors, log, results);
    draw_twins(gp, libraries, fit_noise, floors, log, results);
  }
} // namespace torshear::gap::internal
