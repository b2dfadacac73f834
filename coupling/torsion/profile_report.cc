#include "coupling/torsion/profile_report.h"

#include "common/csv_writer.h"
#include "common/report_format.h"
#include "coupling/analysis/profile_metrics.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace torshear::coupling
{
  namespace
  {

    /** Linear interpolation of y(x) at x0 (x increasing); NaN outside. */
    double interpolate(const std::vector<double> &x,
                       const std::vector<double> &y, const double x0)
    {
      for (std::size_t k = 1; k < x.size(); ++k)
        if (x0 >= x[k - 1] && x0 <= x[k])
          {
            const double s = (x0 - x[k - 1]) / (x[k] - x[k - 1]);
            return y[k - 1] + s * (y[k] - y[k - 1]);
          }
      return NAN;
    }
    /**
     * Writes continuum_profile_<k>.csv and returns the RMS of the DEM's
     * strain profile against the continuum's, over the nominal strain.
     */
    double continuum_strain_rms(const ContinuumProfile &c,
                                const std::string &directory,
                                const unsigned int k, const double rr,
                                const double height)
    {
      std::ostringstream comment;
      comment.precision(8);
      comment << "continuum reference at the top twist " << c.theta
              << " rad: z [m] (DEM heights), twist [rad], gamma at r [-]";
      CsvWriter f(directory + "/continuum_profile_" + std::to_string(k) +
                    ".csv",
                  comment.str(), {"z", "twist", "gamma"}, 8);
      for (std::size_t j = 0; j < c.z.size(); ++j)
        f.row(c.z[j], c.twist[j], c.gamma[j]);
      f.close();
      const auto p =
        read_columns(directory + "/profile_" + std::to_string(k) + ".csv",
                     {"z", "gamma"});
      const double nominal = c.theta * rr / height;
      double s = 0.0;
      unsigned int n = 0;
      for (std::size_t j = 0; j < p[0].size(); ++j)
        {
          const double gc = interpolate(c.z, c.gamma, p[0][j]);
          if (std::isfinite(gc) && std::isfinite(p[1][j]))
            {
              const double d = (p[1][j] - gc) / nominal;
              s += d * d;
              ++n;
            }
        }
      return n > 0 ? std::sqrt(s / n) : NAN;
    }
  } // namespace

  std::string
  write_profile_section(const std::string &directory,
                        const std::vector<AmplitudeResult> &r,
                        const ContinuumAlongsideInput &in,
                        const std::vector<ContinuumProfile> &continuum)
  {
    const double rr = in.representative_radius * in.radius;
    std::ostringstream md;
    CsvWriter csv(directory + "/profiles.csv",
                  "per amplitude: R^2 of a line through the twist profile, "
                  "twist band height (above the level where the twist reaches "
                  "10 % of the top strip's) [m] and over H [-], T(0.8 R)/T(R) "
                  "at H/2 [-], continuum lab-way G [Pa], RMS of "
                  "gamma/gamma_nominal DEM - continuum [-]",
                  {"amplitude", "r2", "band_height", "band_over_H",
                   "torque_ratio", "G_continuum", "rms_gamma"},
                  8);
    md
      << "## Along the height\n\n"
      << "Twist and strain: amplitudes in phase with the top twist over "
         "each amplitude's cycles (`profiles.png`); the twist band is the part of the height above "
         "the level where the twist reaches 10 % of the top strip's "
         "(docs/theory/torsion_test.md). The study: T(0.8 R)/T(R) about "
         "0.9, twist linear at the smallest amplitude, band about H/2 (G1) "
         "or H/3 (G2) at the largest.\n\n";
    if (!continuum.empty())
      md << "Continuum reference (fem/, axisymmetric, the deformable height "
            "between the fixed base band and the glued band, "
            "Hardin-Drnevich backbone): G_ref = "
         << format_number(1e-6 * continuum.front().material_modulus)
         << " MPa at mid-height (set so that its lab-way G at small strain "
            "equals the DEM's G0 = "
         << format_number(1e-6 * in.shear_modulus)
         << " MPa: the rigid bands stiffen the lab-way modulus), pressure "
            "exponent "
         << in.pressure_exponent
         << ", gamma_r = " << format_number(100.0 * in.reference_strain)
         << " % (hyperbolic fit to the DEM's G/G0).\n\n";
    md << "| amplitude [%] | twist R^2 | twist band [mm] | band / H | "
          "T(0.8R)/T(R) | continuum G [MPa] | RMS gamma/gamma_nom DEM - "
          "continuum |\n|---|---|---|---|---|---|---|\n";
    for (unsigned int k = 0; k < r.size(); ++k)
      {
        const auto m = read_profile_metrics(directory, k, in.height, in.radius);
        double g_cont = NAN, rms = NAN;
        if (k < continuum.size())
          {
            g_cont = continuum[k].modulus;
            rms =
              continuum_strain_rms(continuum[k], directory, k, rr, in.height);
          }
        csv.row(r[k].amplitude_percent, m.linearity_r2, m.band_height,
                m.band_height / in.height, m.torque_ratio, g_cont, rms);
        md << "| " << format_number(r[k].amplitude_percent) << " | "
           << format_number(m.linearity_r2, 4) << " | "
           << format_number(1e3 * m.band_height, 3) << " | "
           << format_number(m.band_height / in.height, 3) << " | "
           << format_number(m.torque_ratio, 3) << " | "
           << format_number(1e-6 * g_cont) << " | " << format_number(rms, 3)
           << " |\n";
      }
    csv.close();
    md << "\n";
    return md.str();
  }
} // namespace torshear::coupling
