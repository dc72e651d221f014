// rpd plan check FILE: parse a plan or condition file (text, or JSON when the name ends in .json),
// validate it and print it normalized. rpd plan translate FILE: translate a straight-line plan of
// the file to a robot language (VAL II) or the neutral command list.
//
// Errors: a malformed file prints "FILE:LINE:COL: expected ...; got ..." on stderr and exits 2; a
// plan file that parses but does not validate prints one "FILE:LINE:COL: message" per problem and
// exits 2.

#include <cstdio>
#include <string>

#include "framework/cli/command_registry.h"
#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/language/json_format.h"
#include "framework/language/plan_check.h"
#include "framework/language/text_format.h"
#include "framework/language/translator.h"

namespace rpd::cli {
namespace {

using namespace rpd::language;

bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// reads FILE as text or JSON; a parse error is printed as is and ends rpd with code 2
Document Load(const std::string& path) {
  const std::string text = core::ReadFile(path);
  try {
    return EndsWith(path, ".json") ? ParseJson(text, path) : ParseDocument(text, path);
  } catch (const rpd::ParseError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    throw ExitCode{2};
  }
}

void CheckValid(const Document& doc, const std::string& path) {
  if (doc.kind != Document::Kind::kPlanFile) return;
  const auto issues = Validate(doc.plans);
  for (const auto& issue : issues) {
    std::fprintf(stderr, "%s: %s\n", FormatLocation(path, issue.line, issue.column).c_str(),
                 issue.message.c_str());
  }
  if (!issues.empty()) throw ExitCode{2};
}

void AddPlanCommands(CLI::App& app) {
  auto* plan = app.add_subcommand("plan", "planning-language files: check, translate");
  plan->require_subcommand(1);

  auto* check = plan->add_subcommand(
      "check", "parse a plan or condition file, validate it and print it normalized");
  static std::string check_file;
  static bool canonical = false;
  static bool as_json = false;
  check->add_option("FILE", check_file, "plan or condition file (.json: the JSON form)")
      ->required();
  check->add_flag("--canonical", canonical,
                  "sort the literals and disjuncts of every condition (equal conditions print "
                  "equally)");
  check->add_flag("--json", as_json, "print the JSON form instead of the text form");
  check->callback([] {
    CheckOptions options;
    options.canonical = canonical;
    options.json = as_json;
    const CheckResult r = CheckDocumentText(core::ReadFile(check_file), check_file, options);
    std::fwrite(r.output.data(), 1, r.output.size(), stdout);
    std::fwrite(r.errors.data(), 1, r.errors.size(), stderr);
    if (r.exit_code != 0) throw ExitCode{r.exit_code};
  });

  auto* translate = plan->add_subcommand(
      "translate", "translate a plan of BOs and calls (no branches or loops) to a robot language");
  static std::string translate_file;
  static std::string plan_name;
  static std::string language = "val2";
  static std::string output;
  translate->add_option("FILE", translate_file, "plan file")->required();
  translate->add_option("--plan", plan_name, "the plan to translate (default: the last one)");
  translate->add_option("--to", language, "target language: val2 (default) or commands");
  translate->add_option("-o,--output", output, "write here (atomically) instead of stdout");
  translate->callback([] {
    const Document doc = Load(translate_file);
    if (doc.kind != Document::Kind::kPlanFile || doc.plans.plans.empty()) {
      throw rpd::DataError(translate_file + ": expected a plan file with at least one plan");
    }
    CheckValid(doc, translate_file);
    const Operator* chosen =
        plan_name.empty() ? &doc.plans.plans.back() : doc.plans.Find(plan_name);
    if (!chosen) {
      throw rpd::ConfigError(translate_file +
                             ": --plan: expected the name of a plan of the file; got '" +
                             plan_name + "'");
    }
    const auto translator = MakeTranslator(language);
    const std::string out =
        translator->Translate(FlattenStraightLine(*chosen, doc.plans), chosen->name);
    if (output.empty()) {
      std::fwrite(out.data(), 1, out.size(), stdout);
    } else {
      core::WriteFileAtomically(output, out);
    }
  });
}
RPD_REGISTER_COMMANDS(AddPlanCommands);

}  // namespace
}  // namespace rpd::cli
