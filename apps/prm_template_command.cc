// torshear prm-template COMMAND | --markdown: a runnable starting case for a
// command (a shipped example, its inputs by absolute path), or every
// parameter with default, unit and range as a Markdown table.
#include "apps/commands.h"
#include "apps/script_directory.h"
#include "common/errors.h"
#include "dem/dem_parameters.h"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>

namespace torshear::apps
{
  namespace
  {
    void markdown(const boost::property_tree::ptree &tree,
                  const std::string &path, std::ostream &out)
    {
      for (const auto &child : tree)
        {
          const auto &node = child.second;
          const std::string name =
            dealii::Patterns::Tools::Convert<std::string>::to_value(
              child.first);
          if (node.get_optional<std::string>("value"))
            {
              std::string doc = node.get<std::string>("documentation", "");
              doc = std::regex_replace(doc, std::regex("\\|"), "\\|");
              std::string pattern =
                node.get<std::string>("pattern_description", "");
              pattern = std::regex_replace(pattern, std::regex("\\|"), "\\|");
              out << "| `" << path << name << "` | `"
                  << node.get<std::string>("default_value", "") << "` | "
                  << pattern << " | " << doc << " |\n";
            }
          else
            markdown(node, path + name + "/", out);
        }
    }

    // The shipped example each command starts from (examples/).
    const std::map<std::string, std::string> &starting_cases()
    {
      static const std::map<std::string, std::string> cases{
        {"dem", "settling_column_g1.prm"}, {"specimen", "g1_specimen.prm"},
        {"run", "g1_ts_test.prm"},         {"gap", "g1_gap.prm"},
        {"continuum", "continuum_g1.prm"}, {"curves", "lab_curves.prm"}};
      return cases;
    }

    // An input file named relative to the example, made absolute so that
    // the printed case runs from anywhere; anything else (output
    // directories, keywords, numbers) as it is.
    std::string absolute_if_input(const std::string &item,
                                  const std::filesystem::path &dir)
    {
      static const std::regex file(
        "^(\\s*)([^\\s:][^:]*?\\.(prm|csv|h5|json))(\\s*)$");
      std::smatch m;
      if (!std::regex_match(item, m, file) ||
          std::filesystem::path(m[2].str()).is_absolute() ||
          !std::filesystem::exists(dir / m[2].str()))
        return item;
      return m[1].str() + (dir / m[2].str()).lexically_normal().string() +
             m[4].str();
    }

    // one "set NAME = VALUE" line: each comma-separated item, and the value
    // part of a "KEY: VALUE" item
    std::string rewrite_line(const std::string &line,
                             const std::filesystem::path &dir)
    {
      static const std::regex set("^(\\s*set [^=]*=)(.*)$");
      std::smatch m;
      if (!std::regex_match(line, m, set))
        return line;
      std::string out = m[1].str();
      const std::string value = m[2].str();
      std::size_t start = 0;
      while (start <= value.size())
        {
          const std::size_t end =
            std::min(value.find(',', start), value.size());
          std::string item = value.substr(start, end - start);
          const std::size_t colon = item.find(':');
          if (colon != std::string::npos)
            item = item.substr(0, colon + 1) +
                   absolute_if_input(item.substr(colon + 1), dir);
          else
            item = absolute_if_input(item, dir);
          out += item + (end < value.size() ? "," : "");
          start = end + 1;
        }
      return out;
    }

    int print_starting_case(const std::string &command)
    {
      const std::filesystem::path dir = example_directory();
      const std::string name = starting_cases().at(command);
      std::ifstream in(dir / name);
      if (!in)
        throw InputError("prm-template: the example '" + (dir / name).string() +
                         "' is missing (set TORSHEAR_EXAMPLES to the "
                         "examples' directory).");
      std::ostringstream out;
      out << "# A starting case for 'torshear " << command
          << "', from examples/" << name
          << " (its input files named by absolute path).\n"
             "# Check it with 'torshear prm-check FILE'; every parameter "
             "with its default, unit and range: 'torshear prm-template "
             "--markdown'.\n";
      for (std::string line; std::getline(in, line);)
        out << rewrite_line(line, dir) << '\n';
      std::cout << out.str();
      return 0;
    }

    int print_reference()
    {
      dealii::ParameterHandler prm;
      declare_all_parameters(prm);
      std::stringstream json;
      prm.print_parameters(json, dealii::ParameterHandler::JSON);
      boost::property_tree::ptree tree;
      boost::property_tree::read_json(json, tree);
      std::cout << "# Parameters\n\nGenerated by `torshear prm-template "
                   "--markdown`. Units are in brackets in each "
                   "description.\n\n"
                << "| parameter | default | allowed | meaning |\n"
                << "|---|---|---|---|\n";
      markdown(tree, "", std::cout);
      return 0;
    }

    struct TemplateArguments
    {
      std::string command;
      bool as_markdown = false;
    };

    int run(const TemplateArguments &a)
    {
      if (a.as_markdown)
        return print_reference();
      if (a.command.empty())
        throw InputError(
          "prm-template: name the command whose starting case to print "
          "(dem, specimen, run, gap, continuum, curves), or --markdown for "
          "the reference of every parameter.");
      return print_starting_case(a.command);
    }
  } // namespace

  Command add_prm_template_command(CLI::App &front)
  {
    auto a = std::make_shared<TemplateArguments>();
    CLI::App *c = add_subcommand(
      front, "prm-template",
      "A valid, runnable starting case for a command (it passes prm-check), "
      "or with --markdown every parameter of every module with its "
      "default, unit and allowed range (docs/parameters/parameters.md).",
      "torshear prm-template run > my_test.prm");
    std::vector<std::string> names;
    for (const auto &[name, file] : starting_cases())
      names.push_back(name);
    c->add_option("COMMAND", a->command,
                  "the command: dem, specimen, run, gap, continuum, curves")
      ->check(CLI::IsMember(names));
    c->add_flag("--markdown", a->as_markdown,
                "the reference of every parameter as a Markdown table");
    return {c, [a] { return run(*a); }, Distribution::one_rank, false};
  }
} // namespace torshear::apps
