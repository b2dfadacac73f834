#include "coupling/specimen_end.h"

#include "dem/errors.h"
#include "dem/specimen_builder.h"

#include <deal.II/base/utilities.h>

#include <fstream>
#include <vector>

namespace torshear::coupling
{
  SpecimenEnd specimen_end(const std::string &specimen_directory)
  {
    SpecimenEnd e;
    e.stage = dem::SpecimenBuilder::stage_names().back();
    const std::string file = specimen_directory + "/" + e.stage + "/stage.csv";
    std::ifstream in(file);
    if (!in)
      return e;
    std::string line;
    std::vector<std::string> header, row;
    while (std::getline(in, line))
      {
        if (line.empty() || line[0] == '#')
          continue;
        (header.empty() ? header : row) =
          dealii::Utilities::split_string_list(line, ',');
      }
    const auto column = [&](const std::string &name) -> const std::string & {
      for (std::size_t k = 0; k < header.size() && k < row.size(); ++k)
        if (header[k] == name)
          return row[k];
      throw InputError(file + ": no column '" + name + "' with a value.");
    };
    try
      {
        e.at_rest = std::stoi(column("at_rest")) != 0;
        e.time = std::stod(column("time"));
        e.rms_speed = std::stod(column("rms_speed"));
      }
    catch (const std::logic_error &) // invalid_argument, out_of_range
      {
        throw InputError(file + ": its row is not numbers.");
      }
    e.found = true;
    return e;
  }
} // namespace torshear::coupling
