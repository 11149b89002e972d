#include "pipeline/cli/completion.hpp"

#include <iostream>
#include <sstream>
#include <vector>

namespace magpend::cli {
namespace {

// How a value is completed: from a word list, as a folder, a file, a spec (or a folder of specs),
// or not at all (a number, a name).
std::string ValueCompletion(const std::string& type) {
  if (const auto open = type.find('{'); open != std::string::npos) {
    const auto close = type.find('}', open);
    std::string words = type.substr(open + 1, close - open - 1);
    for (char& c : words)
      if (c == ',') c = ' ';
    return "COMPREPLY=($(compgen -W \"" + words + "\" -- \"${cur}\"))";
  }
  if (type.find("SPEC") != std::string::npos)
    return "COMPREPLY=($(compgen -f -X '!*.yaml' -- \"${cur}\") $(compgen -d -- \"${cur}\"))";
  if (type.find("DIR") != std::string::npos) return "COMPREPLY=($(compgen -d -- \"${cur}\"))";
  if (type.find("FILE") != std::string::npos || type.find("PATH") != std::string::npos)
    return "COMPREPLY=($(compgen -f -- \"${cur}\"))";
  return "COMPREPLY=()";
}

// Every spelling of an option: -q --quiet.
std::vector<std::string> Spellings(const CLI::Option* o) {
  std::vector<std::string> out;
  for (const std::string& s : o->get_snames()) out.push_back("-" + s);
  for (const std::string& l : o->get_lnames()) out.push_back("--" + l);
  return out;
}

// One subcommand's case: the values its options take, its words, its positional arguments.
void SubcommandCase(const CLI::App& sub, std::ostream& out) {
  std::string words, positional = "COMPREPLY=()";
  out << "    " << sub.get_name() << ")\n      case \"${prev}\" in\n";
  for (const CLI::Option* o : sub.get_options({})) {
    if (o->get_positional()) {
      positional = ValueCompletion(o->get_type_name());
      continue;
    }
    const std::vector<std::string> names = Spellings(o);
    for (const std::string& n : names) words += (words.empty() ? "" : " ") + n;
    if (o->get_expected_max() == 0 || names.empty()) continue;  // a flag
    std::string pattern;
    for (const std::string& n : names) pattern += (pattern.empty() ? "" : "|") + n;
    out << "        " << pattern << ") " << ValueCompletion(o->get_type_name()) << "; return ;;\n";
  }
  out << "      esac\n      words=\"" << words << "\"\n";
  out << "      if [[ \"${cur}\" != -* ]]; then " << positional << "; return; fi\n      ;;\n";
}

}  // namespace

std::string BashCompletion(const CLI::App& app) {
  std::ostringstream out;
  std::string subcommands, top;
  for (const CLI::App* sub : app.get_subcommands({}))
    subcommands += (subcommands.empty() ? "" : " ") + sub->get_name();
  for (const CLI::Option* o : app.get_options({}))
    for (const std::string& n : Spellings(o)) top += " " + n;
  out << "# bash completion for magpend, written by `magpend completion` from its command line.\n"
         "# Installed as share/bash-completion/completions/magpend; from a build:\n"
         "#   source <(build/magpend completion)\n"
         "_magpend() {\n"
         "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\" "
         "words=\"\"\n"
         "  if [[ ${COMP_CWORD} -eq 1 ]]; then\n"
         "    COMPREPLY=($(compgen -W \""
      << subcommands << top
      << "\" -- \"${cur}\"))\n"
         "    return\n"
         "  fi\n"
         "  case \"${COMP_WORDS[1]}\" in\n";
  for (const CLI::App* sub : app.get_subcommands({})) SubcommandCase(*sub, out);
  out << "  esac\n"
         "  COMPREPLY=($(compgen -W \"${words}\" -- \"${cur}\"))\n"
         "}\n"
         "complete -o filenames -F _magpend magpend\n";
  return out.str();
}

Command AddCompletionCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "completion", "Print the bash completion of magpend (source <(magpend completion))");
  return {sub, [&app] {
            std::cout << BashCompletion(app);
            return kOk;
          }};
}

}  // namespace magpend::cli
