#include "oracles/console_oracle.h"

#include <algorithm>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/dialog/review.h"
#include "framework/dialog/session.h"
#include "framework/language/text_format.h"
#include "framework/trace/bo_kind.h"

namespace rpd::oracles {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> Words(std::string s) {
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream is(s);
  std::vector<std::string> out;
  for (std::string w; is >> w;) out.push_back(w);
  return out;
}

// a 1-based number in [1, n] or nullopt
std::optional<int> Number(const std::string& w, size_t n) {
  if (w.empty() || w.size() > 9 || !std::all_of(w.begin(), w.end(), ::isdigit)) {
    return std::nullopt;
  }
  const int k = std::stoi(w);
  if (k < 1 || static_cast<size_t>(k) > n) return std::nullopt;
  return k - 1;
}

}  // namespace

ConsoleOracle::ConsoleOracle(std::istream& in, std::ostream& out) : in_(in), out_(out) {}

std::string ConsoleOracle::ReadLine(const std::string& waiting_for) {
  out_.flush();
  std::string line;
  if (!std::getline(in_, line)) {
    throw IoError(fmt::format("console oracle: end of input while waiting for {}", waiting_for));
  }
  return Trim(line);
}

std::vector<int> ConsoleOracle::AskNumbers(const std::string& prompt, size_t n, bool allow_all,
                                           const std::string& waiting_for) {
  while (true) {
    out_ << prompt;
    const std::string line = ReadLine(waiting_for);
    if (allow_all && line == "all") {
      std::vector<int> all(n);
      for (size_t i = 0; i < n; ++i) all[i] = static_cast<int>(i);
      return all;
    }
    if (line == "none" || (!allow_all && line.empty())) return {};
    std::set<int> chosen;
    std::string error;
    const auto words = Words(line);
    if (words.empty()) error = "expected numbers, 'all' or 'none'";
    for (const auto& w : words) {
      const auto k = Number(w, n);
      if (!k) {
        error = fmt::format("'{}' is not a number from 1 to {}", w, n);
        break;
      }
      chosen.insert(*k);
    }
    if (error.empty()) return {chosen.begin(), chosen.end()};
    out_ << "invalid input: " << error << "; try again\n";
  }
}

std::vector<dialog::VariableChoice> ConsoleOracle::AskVariables(
    const std::vector<language::Term>& constants, const std::vector<std::string>& names,
    const std::string& waiting_for) {
  if (constants.empty()) return {};
  out_ << "constants:\n";
  for (size_t i = 0; i < constants.size(); ++i) {
    out_ << fmt::format("  {:>2}  {}  (as ?{})\n", i + 1, language::FormatTerm(constants[i]),
                        names[i]);
  }
  while (true) {
    out_ << "make variables of (numbers, N=name; empty: none)> ";
    const std::string line = ReadLine(waiting_for);
    std::vector<dialog::VariableChoice> out;
    std::string error;
    for (const auto& w : Words(line)) {
      const auto eq = w.find('=');
      const auto k = Number(w.substr(0, eq), constants.size());
      if (!k) {
        error = fmt::format("'{}' is not a number from 1 to {}", w.substr(0, eq), constants.size());
        break;
      }
      const std::string name = eq == std::string::npos ? names[*k] : w.substr(eq + 1);
      if (!dialog::IsValidVariableName(name)) {
        error = fmt::format("'{}' is not a variable name", name);
        break;
      }
      if (std::any_of(out.begin(), out.end(), [&](const auto& v) { return v.constant == *k; })) {
        error = fmt::format("constant {} given twice", *k + 1);
        break;
      }
      out.push_back({*k, name});
    }
    if (error.empty()) return out;
    out_ << "invalid input: " << error << "; try again\n";
  }
}

void ConsoleOracle::ShowReask(const dialog::Reask& reask) {
  if (reask.attempt == 0) return;
  out_ << fmt::format("your answer was not used: {}\nasked again (re-ask {}):\n", reask.reason,
                      reask.attempt);
}

dialog::SegmentationAnswer ConsoleOracle::Answer(const dialog::SegmentationQuestion& q) {
  ShowReask(q.reask);
  out_ << "segmentation review: the BO sequence found\n";
  for (size_t i = 0; i < q.lines.size(); ++i) {
    out_ << fmt::format("  {:>3}  {}  [{}, {}]\n", i + 1, q.lines[i], q.items[i].first,
                        q.items[i].last);
  }
  const std::string waiting = "the segmentation review";
  while (true) {
    out_ << "accept the segmentation? [y/n]> ";
    const std::string line = ReadLine(waiting);
    if (line == "y" || line == "yes") return {};
    if (line == "n" || line == "no") break;
    out_ << "invalid input: expected y or n; try again\n";
  }
  dialog::SegmentationAnswer a;
  a.accept = false;
  const size_t n = q.items.size();
  const std::string usage = fmt::format(
      "expected NUMBER KIND (relabel), d NUMBER (delete), i NUMBER KIND FIRST LAST (insert "
      "before BO NUMBER, 1 to {}), m NUMBER SAMPLE (move the start of BO NUMBER) or m end SAMPLE; "
      "KIND one of {}",
      n + 1, fmt::join(trace::BoNames(), ", "));
  while (true) {
    out_ << "edit (NUMBER KIND | d NUMBER | i NUMBER KIND FIRST LAST | m NUMBER|end SAMPLE; "
            "empty line: done)> ";
    const std::string line = ReadLine(waiting);
    if (line.empty()) {
      if (a.edits.empty()) a.accept = true;  // no edit: the proposal as it is
      return a;
    }
    const auto w = Words(line);
    std::optional<dialog::SegmentationEdit> e;
    const auto sample = [](const std::string& x) -> std::optional<int> {
      if (x.empty() || x.size() > 9 || !std::all_of(x.begin(), x.end(), ::isdigit)) {
        return std::nullopt;
      }
      return std::stoi(x);
    };
    if (w.size() == 2 && Number(w[0], n) && trace::ParseBoKind(w[1])) {
      e = dialog::SegmentationEdit{dialog::EditKind::kRelabel, *Number(w[0], n),
                                   *trace::ParseBoKind(w[1]), -1, -1};
    } else if (w.size() == 2 && w[0] == "d" && Number(w[1], n)) {
      e = dialog::SegmentationEdit{dialog::EditKind::kDelete, *Number(w[1], n),
                                   trace::BoKind::kTransfer, -1, -1};
    } else if (w.size() == 5 && w[0] == "i" && Number(w[1], n + 1) && trace::ParseBoKind(w[2]) &&
               sample(w[3]) && sample(w[4])) {
      e = dialog::SegmentationEdit{dialog::EditKind::kInsert, *Number(w[1], n + 1),
                                   *trace::ParseBoKind(w[2]), *sample(w[3]), *sample(w[4])};
    } else if (w.size() == 3 && w[0] == "m" && (w[1] == "end" || Number(w[1], n)) && sample(w[2])) {
      e = dialog::SegmentationEdit{dialog::EditKind::kMove,
                                   w[1] == "end" ? static_cast<int>(n) : *Number(w[1], n),
                                   trace::BoKind::kTransfer, *sample(w[2]), -1};
    }
    if (!e) {
      out_ << "invalid input: " << usage << "; try again\n";
      continue;
    }
    // each edit must apply together with the ones before it
    std::vector<dialog::SegmentationEdit> with = a.edits;
    with.push_back(*e);
    try {
      dialog::ApplyEdits(q.items, with);
    } catch (const DataError& error) {
      out_ << "invalid input: " << error.what() << "; try again\n";
      continue;
    }
    a.edits = std::move(with);
  }
}

dialog::IntentionAnswer ConsoleOracle::Answer(const dialog::IntentionQuestion& q) {
  ShowReask(q.reask);
  out_ << fmt::format("intention, {} ({}): which postcondition atoms did you intend?\n",
                      q.group_name, q.object);
  for (size_t i = 0; i < q.atoms.size(); ++i) {
    out_ << fmt::format("  {:>2}  {}\n", i + 1, language::FormatLiteral(q.atoms[i]));
  }
  const std::string waiting = "the intention of " + q.group_name;
  dialog::IntentionAnswer a;
  a.selected = AskNumbers("intended (numbers, all, none)> ", q.atoms.size(), true, waiting);
  a.variables = AskVariables(q.constants, q.suggested_names, waiting);
  return a;
}

dialog::CriterionAnswer ConsoleOracle::Answer(const dialog::CriterionQuestion& q) {
  ShowReask(q.reask);
  out_ << fmt::format("object selection criterion, {} ({}): which literals must stay?\n",
                      q.group_name, q.object);
  for (size_t i = 0; i < q.literals.size(); ++i) {
    out_ << fmt::format("  {:>2}  {}\n", i + 1, language::FormatLiteral(q.literals[i]));
  }
  const std::string waiting = "the criterion of " + q.group_name;
  dialog::CriterionAnswer a;
  a.keep = AskNumbers("keep (numbers, all, none)> ", q.literals.size(), true, waiting);
  a.variables = AskVariables(q.constants, q.suggested_names, waiting);
  return a;
}

dialog::LoopAnswer ConsoleOracle::Answer(const dialog::LoopQuestion& q) {
  ShowReask(q.reask);
  const std::string subject =
      q.group_names.empty() ? "" : q.group_names.front() + "-" + q.group_names.back();
  out_ << fmt::format("loop: {} look like repetitions of\n  {}\n", subject, q.body);
  const std::string waiting = "the loop over " + subject;
  dialog::LoopAnswer a;
  while (true) {
    out_ << "make them a loop? [y/n]> ";
    const std::string line = ReadLine(waiting);
    if (line == "n" || line == "no") return a;
    if (line == "y" || line == "yes") break;
    out_ << "invalid input: expected y or n; try again\n";
  }
  a.accept = true;
  while (true) {
    out_ << "kind [while/repeat] (empty: while)> ";
    const std::string line = ReadLine(waiting);
    if (line.empty() || line == "while" || line == "repeat") {
      a.kind = line.empty() ? "while" : line;
      break;
    }
    out_ << "invalid input: expected while or repeat; try again\n";
  }
  while (true) {
    out_ << fmt::format("{} condition (empty: {})> ", a.kind == "while" ? "go-on" : "end",
                        q.proposal.empty() ? "none" : q.proposal);
    std::string line = ReadLine(waiting);
    if (line.empty()) line = q.proposal;
    if (line.empty()) {
      out_ << "invalid input: expected a condition; try again\n";
      continue;
    }
    try {
      language::ParseCondition(line, "input");
      a.condition = line;
      return a;
    } catch (const ParseError& e) {
      out_ << "invalid input: " << e.what() << "; try again\n";
    }
  }
}

}  // namespace rpd::oracles
