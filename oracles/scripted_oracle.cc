#include "oracles/scripted_oracle.h"

#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/dialog/session.h"
#include "framework/language/text_format.h"
#include "oracles/matching.h"

namespace rpd::oracles {
namespace {

std::string Offered(const std::vector<language::Literal>& items) {
  std::string out;
  for (const auto& l : items) out += (out.empty() ? "" : ", ") + language::FormatLiteral(l);
  return out.empty() ? "nothing" : out;
}
std::string Offered(const std::vector<language::Term>& items) {
  std::string out;
  for (const auto& t : items) out += (out.empty() ? "" : ", ") + language::FormatTerm(t);
  return out.empty() ? "nothing" : out;
}

class Locator {
 public:
  Locator(const std::string& file, const YAML::Node& root) : file_(file), root_(root) {}
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                         const std::string& message) const {
    const std::string where = node ? core::YamlLocation(file_, node.Mark()) : file_;
    throw ConfigError(fmt::format("{}: {}: {}", where, path, message));
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  YAML::Node root_;
};

// parses a literal written in the answers file; errors point at the item
language::Literal LiteralAt(const Locator& loc, const YAML::Node& node, const std::string& path,
                            const std::string& text) {
  try {
    return ParseLiteral(text, "literal");
  } catch (const ParseError& e) {
    loc.Fail(node, path,
             fmt::format("expected one literal of the planning language; got '{}' ({})", text,
                         e.what()));
  }
}
language::Term TermAt(const Locator& loc, const YAML::Node& node, const std::string& path,
                      const std::string& text) {
  try {
    return ParseTerm(text, "constant");
  } catch (const ParseError& e) {
    loc.Fail(
        node, path,
        fmt::format("expected one term of the planning language; got '{}' ({})", text, e.what()));
  }
}

// selected (or kept) indices from `chosen` and `excluded` lists; checks every item
std::vector<int> Choose(const Locator& loc, const YAML::Node& entry, const std::string& path,
                        const char* chosen_key, const std::vector<std::string>& chosen,
                        const char* excluded_key, const std::vector<std::string>& excluded,
                        const std::vector<language::Literal>& offered, const std::string& subject,
                        double tol) {
  std::set<int> in, out;
  for (size_t i = 0; i < chosen.size(); ++i) {
    const YAML::Node node = entry[chosen_key][i];
    const std::string p = fmt::format("{}.{}[{}]", path, chosen_key, i);
    const int k = FindLiteral(offered, LiteralAt(loc, node, p, chosen[i]), tol);
    if (k < 0) {
      loc.Fail(node, p,
               fmt::format("'{}' was not offered for {}; offered: {}", chosen[i], subject,
                           Offered(offered)));
    }
    if (!in.insert(k).second) {
      loc.Fail(node, p, fmt::format("contradictory answers: '{}' is listed twice", chosen[i]));
    }
  }
  for (size_t i = 0; i < excluded.size(); ++i) {
    const YAML::Node node = entry[excluded_key][i];
    const std::string p = fmt::format("{}.{}[{}]", path, excluded_key, i);
    const int k = FindLiteral(offered, LiteralAt(loc, node, p, excluded[i]), tol);
    if (k < 0) {
      loc.Fail(node, p,
               fmt::format("'{}' was not offered for {}; offered: {}", excluded[i], subject,
                           Offered(offered)));
    }
    if (in.count(k)) {
      loc.Fail(node, p,
               fmt::format("contradictory answers: '{}' is in both {} and {}", excluded[i],
                           chosen_key, excluded_key));
    }
    if (!out.insert(k).second) {
      loc.Fail(node, p, fmt::format("contradictory answers: '{}' is listed twice", excluded[i]));
    }
  }
  return {in.begin(), in.end()};
}

std::vector<dialog::VariableChoice> Variables(const Locator& loc, const YAML::Node& entry,
                                              const std::string& path,
                                              const std::vector<ScriptedVariable>& vars,
                                              const std::vector<language::Term>& offered,
                                              const std::string& subject, double tol,
                                              std::map<std::string, NamedConstant>* names) {
  std::vector<dialog::VariableChoice> out;
  for (size_t i = 0; i < vars.size(); ++i) {
    const YAML::Node node = entry["variables"][i];
    const std::string p = fmt::format("{}.variables[{}]", path, i);
    const int k = FindTerm(offered, TermAt(loc, node, p, vars[i].constant), tol);
    if (k < 0) {
      loc.Fail(node, p,
               fmt::format("constant '{}' was not offered for {}; offered: {}", vars[i].constant,
                           subject, Offered(offered)));
    }
    for (const auto& v : out) {
      if (v.constant == k) {
        loc.Fail(node, p,
                 fmt::format("contradictory answers: constant '{}' is made a variable twice",
                             vars[i].constant));
      }
    }
    if (!dialog::IsValidVariableName(vars[i].name)) {
      loc.Fail(node["name"], p + ".name",
               fmt::format("expected a variable name (a letter, then letters, digits, _ or -); "
                           "got '{}'",
                           vars[i].name));
    }
    // one name stands for one constant, across all questions
    const auto it = names->find(vars[i].name);
    if (it != names->end() && !TermsAgree(it->second.constant, offered[k], tol)) {
      loc.Fail(node, p,
               fmt::format("contradictory answers: constants '{}' and '{}' are both named '{}' "
                           "(the first at {})",
                           language::FormatTerm(it->second.constant), vars[i].constant,
                           vars[i].name, it->second.where));
    }
    for (const auto& [other, named] : *names) {
      if (other != vars[i].name && TermsAgree(named.constant, offered[k], tol)) {
        loc.Fail(node, p,
                 fmt::format("contradictory answers: constant '{}' is named '{}' here and '{}' "
                             "at {}",
                             vars[i].constant, vars[i].name, other, named.where));
      }
    }
    if (it == names->end()) {
      (*names)[vars[i].name] = {offered[k], core::YamlLocation(loc.file(), node.Mark())};
    }
    out.push_back({k, vars[i].name});
  }
  return out;
}

// the entry of `list` (under `key`) for `group` at ask `attempt` (1-based): the one with the
// highest attempt not above it; nullptr if none
template <typename T>
const T* FindEntry(const Locator& loc, const YAML::Node& root, const char* key,
                   const std::vector<T>& list, const std::string& group, int attempt,
                   size_t* index) {
  const T* found = nullptr;
  for (size_t i = 0; i < list.size(); ++i) {
    if (list[i].group != group) continue;
    for (size_t j = 0; j < i; ++j) {
      if (list[j].group == group && list[j].attempt == list[i].attempt) {
        loc.Fail(root[key][i], fmt::format("{}[{}]", key, i),
                 fmt::format("contradictory answers: {} is answered twice for attempt {} (also "
                             "by {}[{}])",
                             group, list[i].attempt, key, j));
      }
    }
    if (list[i].attempt > attempt) continue;
    if (!found || list[i].attempt > found->attempt) {
      found = &list[i];
      *index = i;
    }
  }
  return found;
}

}  // namespace

ScriptedOracle::ScriptedOracle(const ScriptedOracleOptions& options)
    : ScriptedOracle(core::ReadFile(options.answers), options.answers, options.position_tolerance) {
}

ScriptedOracle::ScriptedOracle(std::string_view text, std::string file_name,
                               double position_tolerance)
    : file_(std::move(file_name)), tolerance_(position_tolerance) {
  root_ = core::ParseYaml(text, file_);
  core::LoadYamlNode(root_, file_, "", &answers_);
}

dialog::SegmentationAnswer ScriptedOracle::Answer(const dialog::SegmentationQuestion& q) {
  dialog::SegmentationAnswer a;
  if (!answers_.segmentation) return a;
  a.accept = answers_.segmentation->accept;
  if (a.accept) return a;
  const int n = static_cast<int>(q.items.size());
  for (const ScriptedEdit& s : answers_.segmentation->edits) {
    dialog::SegmentationEdit e;
    e.kind = s.edit == "relabel"  ? dialog::EditKind::kRelabel
             : s.edit == "insert" ? dialog::EditKind::kInsert
             : s.edit == "delete" ? dialog::EditKind::kDelete
                                  : dialog::EditKind::kMove;
    e.index = s.end ? n : s.bo.value_or(1) - 1;
    if (s.kind) e.bo = *trace::ParseBoKind(*s.kind);
    if (e.kind == dialog::EditKind::kInsert) {
      e.first = *s.first;
      e.last = *s.last;
    }
    if (e.kind == dialog::EditKind::kMove) e.first = *s.to;
    a.edits.push_back(e);
  }
  // the session checks that they apply (its message names the edit)
  return a;
}

dialog::IntentionAnswer ScriptedOracle::Answer(const dialog::IntentionQuestion& q) {
  const Locator loc(file_, root_);
  size_t index = 0;
  const ScriptedIntention* e = FindEntry(loc, root_, "intention", answers_.intention, q.group_name,
                                         q.reask.attempt + 1, &index);
  const std::string subject = fmt::format("{} ({})", q.group_name, q.object);
  if (!e) {
    throw ConfigError(
        fmt::format("{}: no answer for the intention question about {}", file_, subject));
  }
  const YAML::Node entry = root_["intention"][index];
  const std::string path = fmt::format("intention[{}]", index);
  dialog::IntentionAnswer a;
  a.selected = Choose(loc, entry, path, "select", e->select, "reject", e->reject, q.atoms, subject,
                      tolerance_);
  a.variables =
      Variables(loc, entry, path, e->variables, q.constants, subject, tolerance_, &names_);
  return a;
}

dialog::CriterionAnswer ScriptedOracle::Answer(const dialog::CriterionQuestion& q) {
  const Locator loc(file_, root_);
  size_t index = 0;
  const ScriptedCriterion* e = FindEntry(loc, root_, "criteria", answers_.criteria, q.group_name,
                                         q.reask.attempt + 1, &index);
  const std::string subject = fmt::format("{} ({})", q.group_name, q.object);
  if (!e) {
    throw ConfigError(
        fmt::format("{}: no answer for the criterion question about {}", file_, subject));
  }
  const YAML::Node entry = root_["criteria"][index];
  const std::string path = fmt::format("criteria[{}]", index);
  dialog::CriterionAnswer a;
  a.keep =
      Choose(loc, entry, path, "keep", e->keep, "drop", e->drop, q.literals, subject, tolerance_);
  a.variables =
      Variables(loc, entry, path, e->variables, q.constants, subject, tolerance_, &names_);
  return a;
}

dialog::LoopAnswer ScriptedOracle::Answer(const dialog::LoopQuestion& q) {
  const std::string subject =
      q.group_names.empty() ? std::string("?") : q.group_names.front() + "-" + q.group_names.back();
  const ScriptedLoop* best = nullptr;
  size_t i = 0;
  for (size_t j = 0; j < answers_.loops.size(); ++j) {
    const auto& l = answers_.loops[j];
    if (l.groups != q.group_names || l.attempt > q.reask.attempt + 1) continue;
    if (!best || l.attempt > best->attempt) {
      best = &l;
      i = j;
    }
  }
  if (best) {
    const auto& l = *best;
    dialog::LoopAnswer a;
    a.accept = l.accept;
    a.kind = l.kind;
    a.condition = l.condition;
    if (a.accept && a.condition.empty()) {
      Locator(file_, root_)
          .Fail(root_["loops"][i], fmt::format("loops[{}].condition", i),
                "expected the loop's end condition (accept: true); got none");
    }
    if (a.accept) {
      try {
        language::ParseCondition(a.condition, "condition");
      } catch (const ParseError& err) {
        Locator(file_, root_)
            .Fail(root_["loops"][i]["condition"], fmt::format("loops[{}].condition", i),
                  fmt::format("expected a condition; got '{}' ({})", a.condition, err.what()));
      }
    }
    return a;
  }
  throw ConfigError(fmt::format("{}: no answer for the loop question about {}", file_, subject));
}

dialog::PlaceAnswer ScriptedOracle::Answer(const dialog::PlaceQuestion& q) {
  dialog::PlaceAnswer a;
  const Locator loc(file_, root_);
  size_t i = 0;
  const ScriptedPlace* p =
      FindEntry(loc, root_, "places", answers_.places, q.group_name, q.reask.attempt + 1, &i);
  if (!p) return a;  // no entry: the proposal (the demonstrated point)
  for (size_t k = 0; k < q.options.size(); ++k) {
    if (q.options[k].kind == p->meaning) {
      a.choice = static_cast<int>(k);
      return a;
    }
  }
  std::vector<std::string> offered;
  for (const auto& m : q.options) offered.push_back(dialog::FormatPlaceMeaning(m));
  loc.Fail(root_["places"][i]["meaning"], fmt::format("places[{}].meaning", i),
           fmt::format("expected one of the offered meanings ({}); got '{}'",
                       fmt::join(offered, ", "), p->meaning));
  return a;
}

}  // namespace rpd::oracles
