#include "param_option.h"

#include <optional>

#include "foa/input_error.h"
#include "option_checks.h"

namespace {

const char* const kParam = "--param";

std::string ParamLocation(const std::string& name) { return std::string(kParam) + " " + name; }

}  // namespace

void AddParamOption(CLI::App* command, std::vector<std::string>* texts) {
  command
      ->add_option(kParam, *texts,
                   "A parameter of the assigner, NAME=VALUE with VALUE a number; any parameter "
                   "the assigner declares (`foa assigners` lists them); repeatable, once per "
                   "NAME")
      ->type_name("NAME=X")
      ->allow_extra_args(false);
}

void SetAssignerParameter(const std::string& option, const std::string& name, double value,
                          foa::io::SolveOptions* options) {
  const auto [given, added] = options->parameter_options.emplace(name, option);
  if (!added) {
    throw foa::InputError(
        "command line", ParamLocation(name),
        given->second == option ? "given twice" : "given twice, also as " + given->second);
  }
  options->assigner_parameters[name] = value;
}

void SetParamOptions(const std::vector<std::string>& texts, foa::io::SolveOptions* options) {
  for (const std::string& text : texts) {
    const std::size_t equals = text.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw foa::InputError("command line", kParam,
                            "must be NAME=VALUE, got '" + foa::io::OneLine(text) + "'");
    }
    const std::string name = text.substr(0, equals);
    const std::string location = ParamLocation(name);
    const std::string value = text.substr(equals + 1);
    const std::optional<double> number = ToNumber(value);
    if (!number) {
      throw foa::InputError("command line", location,
                            "must be a number, got '" + foa::io::OneLine(value) + "'");
    }
    SetAssignerParameter(location, name, *number, options);
  }
}
