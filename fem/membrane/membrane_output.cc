// The membrane's VTU snapshots and their PVD index.
#include "fem/membrane/membrane_output.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace torshear::fem
{
  MembraneOutput::MembraneOutput(
    const dealii::Triangulation<2, 3> &triangulation, std::string directory)
    : fe_(dealii::FE_Q<2, 3>(1), 3)
    , directory_(std::move(directory))
  {
    triangulation_.copy_triangulation(triangulation);
    dof_handler_.reinit(triangulation_);
    dof_handler_.distribute_dofs(fe_);
    dof_of_vertex_.resize(triangulation_.n_vertices());
    for (const auto &cell : dof_handler_.active_cell_iterators())
      for (unsigned int v = 0; v < 4; ++v)
        for (unsigned int d = 0; d < 3; ++d)
          dof_of_vertex_[cell->vertex_index(v)][d] =
            cell->vertex_dof_index(v, d);
    std::filesystem::create_directories(directory_);
  }

  std::string MembraneOutput::write(const ExplicitMembrane &m,
                                    const double time)
  {
    return write(m, time, static_cast<unsigned int>(records_.size()));
  }

  void MembraneOutput::take_over(const unsigned int index)
  {
    // our own index: one '<DataSet timestep="t" ... file="f"/>' per line
    std::ifstream pvd(directory_ + "/membrane.pvd");
    const std::regex entry("timestep=\"([^\"]+)\".*file=\"([^\"]+)\"");
    std::smatch m;
    for (std::string line; std::getline(pvd, line) && records_.size() < index;)
      if (line.size() < 1000 && std::regex_search(line, m, entry))
        records_.emplace_back(std::strtod(m[1].str().c_str(), nullptr),
                              m[2].str());
  }

  std::string MembraneOutput::write(const ExplicitMembrane &m,
                                    const double time, const unsigned int index)
  {
    if (records_.empty() && index > 0)
      take_over(index);
    if (records_.size() > index)
      records_.resize(index);
    const auto &k = m.kernel();
    const auto &x = m.position();
    dealii::Vector<double> u(dof_handler_.n_dofs());
    for (unsigned int n = 0; n < k.n_nodes; ++n)
      {
        u[dof_of_vertex_[n][0]] = x.x[n] - k.x0[n];
        u[dof_of_vertex_[n][1]] = x.y[n] - k.y0[n];
        u[dof_of_vertex_[n][2]] = x.z[n] - k.z0[n];
      }
    const auto forces = cell_membrane_forces(k, m.material(), x);
    dealii::Vector<double> hoop(forces.size()), axial(forces.size()),
      shear(forces.size());
    for (unsigned int c = 0; c < forces.size(); ++c)
      {
        hoop[c] = forces[c].hoop;
        axial[c] = forces[c].axial;
        shear[c] = forces[c].shear;
      }
    dealii::DataOut<2, 3> out;
    out.attach_dof_handler(dof_handler_);
    const std::vector<std::string> names(3, "displacement");
    const std::vector<
      dealii::DataComponentInterpretation::DataComponentInterpretation>
      vector(3,
             dealii::DataComponentInterpretation::component_is_part_of_vector);
    out.add_data_vector(u, names, decltype(out)::type_dof_data, vector);
    out.add_data_vector(hoop, "hoop_force_N_per_m");
    out.add_data_vector(axial, "axial_force_N_per_m");
    out.add_data_vector(shear, "shear_force_N_per_m");
    out.build_patches();
    dealii::DataOutBase::VtkFlags flags;
    flags.print_date_and_time = false; // the same state, the same bytes
    out.set_flags(flags);
    char name[32];
    std::snprintf(name, sizeof name, "membrane_%05u.vtu", index);
    const std::string file = directory_ + "/" + name;
    {
      std::ofstream f(file + ".part");
      out.write_vtu(f);
    }
    std::filesystem::rename(file + ".part", file);
    records_.emplace_back(time, name);
    {
      std::ofstream pvd(directory_ + "/membrane.pvd.part");
      dealii::DataOutBase::write_pvd_record(pvd, records_);
    }
    std::filesystem::rename(directory_ + "/membrane.pvd.part",
                            directory_ + "/membrane.pvd");
    return file;
  }
} // namespace torshear::fem
