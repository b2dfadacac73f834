// States kept outside DemSolver that its checkpoints carry (dem_solver.h,
// attach_state; docs/theory/checkpoint.md, "Attached states").
#include "common/errors.h"
#include "dem/dem_solver.h"
#include "dem/hdf5_checks.h"

#include <deal.II/base/hdf5.h>

#include <sstream>

namespace torshear::dem
{
  namespace
  {
    std::string body_key(const std::size_t k)
    {
      return "coupled body " + std::to_string(k);
    }

    std::vector<std::string> split_lines(const std::string &text)
    {
      std::vector<std::string> lines;
      std::istringstream in(text);
      for (std::string line; std::getline(in, line);)
        if (!line.empty())
          lines.push_back(line);
      return lines;
    }
  } // namespace

  void DemSolver::attach_state(const std::string &name,
                               std::function<std::vector<double>()> read)
  {
    if (name.empty() || name.find_first_of("/\n") != std::string::npos ||
        name.rfind("coupled body ", 0) == 0)
      throw InputError("attached state name '" + name +
                       "': not empty, without '/' or a line break, and not "
                       "a coupled body's.");
    attached_.emplace_back(name, std::move(read));
  }

  std::vector<double> DemSolver::loaded_state(const std::string &name) const
  {
    const auto it = loaded_attached_.find(name);
    return it == loaded_attached_.end() ? std::vector<double>() : it->second;
  }

  void DemSolver::write_attached_states(dealii::HDF5::File &f) const
  {
    std::vector<std::pair<std::string, std::vector<double>>> states;
    for (const auto &[name, read] : attached_)
      states.emplace_back(name, read());
    for (std::size_t k = 0; k < bodies_.size(); ++k)
      states.emplace_back(body_key(k), bodies_[k]->state());
    std::string names;
    for (const auto &[name, v] : states)
      if (!v.empty()) // (an empty one is not written)
        names += name + "\n";
    if (names.empty())
      return;
    auto g = f.create_group("attached");
    for (const auto &[name, v] : states)
      if (!v.empty())
        g.write_dataset(name, v);
    f.set_attribute("attached", names);
  }

  void DemSolver::read_attached_states(const std::string &file_name)
  {
    loaded_attached_.clear();
    bool found = false;
    const auto names =
      split_lines(read_string_attribute(file_name, "attached", found));
    std::vector<std::string> paths;
    for (const auto &name : names)
      paths.push_back("attached/" + name);
    require_datasets(file_name, paths); // (before deal.II opens any)
    if (names.empty())
      return;
    {
      dealii::HDF5::File f(file_name, dealii::HDF5::File::FileAccessMode::open);
      for (const auto &name : names)
        loaded_attached_[name] = f.open_group("attached")
                                   .open_dataset(name)
                                   .read<std::vector<double>>();
    }
    for (std::size_t k = 0; k < bodies_.size(); ++k)
      if (const auto v = loaded_state(body_key(k)); !v.empty())
        bodies_[k]->set_state(v);
  }
} // namespace torshear::dem
