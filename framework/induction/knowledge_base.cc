#include "framework/induction/knowledge_base.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/safe_path.h"
#include "framework/language/text_format.h"

namespace rpd::induction {
namespace {

using language::Condition;
using language::Operator;
using language::Term;

struct Objectify {
  std::vector<std::string> objects;  // movable object names of the world

  Term Apply(const Term& t) const {
    if (t.is_symbol() && std::find(objects.begin(), objects.end(), t.name()) != objects.end()) {
      return Term::Variable(t.name());
    }
    return t;
  }
  Condition Apply(Condition c) const {
    for (const auto& o : objects) c = language::ReplaceTerm(c, Term::Symbol(o), Term::Variable(o));
    return c;
  }
  void Apply(Operator* op) const {
    op->pre = Apply(op->pre);
    op->post = Apply(op->post);
    op->condition = Apply(op->condition);
    if (op->kind == Operator::Kind::kBasic) {
      if (op->basic.object) op->basic.object = Apply(*op->basic.object);
      op->basic.selection = Apply(op->basic.selection);
    }
    for (auto& a : op->args) a = Apply(a);
    for (auto& b : op->body) Apply(&b);
    for (auto& b : op->else_body) Apply(&b);
  }
};

std::set<std::string> PlanVariables(const Operator& op) {
  std::set<std::string> out = language::Variables(op.pre);
  for (const auto& v : language::Variables(op.post)) out.insert(v);
  for (const auto& b : op.body) {
    if (b.kind == Operator::Kind::kBasic && b.basic.object && b.basic.object->is_variable()) {
      out.insert(b.basic.object->name());
    }
    for (const auto& v : language::Variables(b.basic.selection)) out.insert(v);
  }
  return out;
}

void RenameCalls(std::vector<Operator>* body, const std::string& prefix,
                 const std::map<std::string, std::vector<std::string>>& params) {
  for (auto& op : *body) {
    if (op.kind == Operator::Kind::kCall) {
      const auto it = params.find(op.name);
      op.name = prefix + op.name;
      op.args.clear();
      if (it != params.end()) {
        for (const auto& p : it->second) op.args.push_back(Term::Variable(p));
      }
    }
    RenameCalls(&op.body, prefix, params);
    RenameCalls(&op.else_body, prefix, params);
  }
}

}  // namespace

bool IsPlanName(const std::string& s) {
  const auto ascii_letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (s.empty() || s.size() > 200 || !ascii_letter(s[0])) return false;
  return std::all_of(s.begin(), s.end(),
                     [&](char c) { return ascii_letter(c) || (c >= '0' && c <= '9') || c == '_'; });
}

StoredPlan MakeStoredPlan(const InducedPlan& plan, const world::World& world,
                          const std::string& name, const std::string& scenario) {
  if (!IsPlanName(name)) {
    throw DataError(
        fmt::format("knowledge base: expected a plan name (a letter, then letters, "
                    "digits or _); got '{}'",
                    name));
  }
  Objectify obj;
  for (const auto& o : world.objects()) {
    if (o.movable()) obj.objects.push_back(o.name);
  }
  StoredPlan out;
  std::map<std::string, std::vector<std::string>> params;
  std::vector<Operator> groups;
  for (size_t i = 1; i < plan.plans.plans.size(); ++i) {
    Operator g = plan.plans.plans[i];
    obj.Apply(&g);
    const auto vars = PlanVariables(g);
    g.params.assign(vars.begin(), vars.end());
    params[g.name] = g.params;
    g.name = name + "_" + g.name;
    groups.push_back(std::move(g));
  }
  Operator main = plan.main();
  obj.Apply(&main);
  RenameCalls(&main.body, name + "_", params);
  // the plan's parameters: the object variables in order of first appearance
  std::vector<std::string> parameters;
  auto add = [&](const std::string& v) {
    if (std::find(parameters.begin(), parameters.end(), v) == parameters.end()) {
      parameters.push_back(v);
    }
  };
  for (size_t k = 0; k < plan.forward.groups.size(); ++k) {
    if (plan.roles[k] == GroupRole::kSuperfluous) continue;
    const Term t = obj.Apply(plan.object_terms[k]);
    if (t.is_variable()) add(t.name());
  }
  for (const auto& v : language::Variables(main.pre)) add(v);
  for (const auto& v : language::Variables(main.post)) add(v);
  for (const auto& g : groups) {
    for (const auto& p : g.params) add(p);
  }
  main.name = name;
  main.params = parameters;
  out.file.plans.push_back(main);
  for (auto& g : groups) out.file.plans.push_back(std::move(g));

  KnowledgeEntry& e = out.entry;
  e.name = name;
  e.file = name + ".plan";
  e.scenario = scenario;
  e.parameters = parameters;
  e.disjuncts = static_cast<int>(main.pre.size());
  e.pre = language::FormatCondition(main.pre);
  e.post = language::FormatCondition(main.post);
  std::set<int> looped_later;
  for (const auto& loop : plan.loops) {
    for (size_t i = 1; i < loop.groups.size(); ++i) looped_later.insert(loop.groups[i]);
  }
  for (size_t k = 0; k < plan.forward.groups.size(); ++k) {
    if (plan.roles[k] == GroupRole::kSuperfluous || looped_later.count(static_cast<int>(k))) {
      continue;
    }
    const GroupTrace& g = plan.forward.groups[k];
    KnowledgeGroup kg;
    kg.plan = name + "_" + g.name;
    const bool in_loop = std::any_of(plan.loops.begin(), plan.loops.end(),
                                     [&](const auto& l) { return l.body_plan == g.name; });
    kg.role =
        in_loop ? "loop" : (plan.roles[k] == GroupRole::kIntended ? "intended" : "conditioned");
    const Term t = obj.Apply(plan.object_terms[k]);
    kg.object = t.name();
    if (in_loop) {
      for (const auto& p : out.file.plans) {
        if (p.name != kg.plan) continue;
        for (const auto& b : p.body) {
          if (b.kind == Operator::Kind::kBasic && b.basic.kind == trace::BoKind::kGrip &&
              b.basic.object) {
            kg.object = b.basic.object->name();
          }
        }
      }
    }
    kg.type = g.type;
    kg.grasp_offset = g.p_grip_W - g.X_WO_start.position;
    kg.place = g.X_WO_end.position;
    kg.place_support = g.support_end;
    e.groups.push_back(kg);
  }
  return out;
}

KnowledgeBase::KnowledgeBase(std::string directory) : directory_(std::move(directory)) {
  const std::string index = directory_ + "/index.yaml";
  if (std::filesystem::exists(index)) index_ = core::LoadYamlFile<KnowledgeIndex>(index);
}

const KnowledgeEntry* KnowledgeBase::Find(const std::string& name) const {
  for (const auto& e : index_.plans) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

void KnowledgeBase::Store(const StoredPlan& plan) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) {
    throw IoError(fmt::format("knowledge base {}: cannot create the directory: {}", directory_,
                              ec.message()));
  }
  const std::string plan_path = core::JoinUnder(directory_, plan.entry.file, "knowledge base plan");
  const std::string index_path = core::JoinUnder(directory_, "index.yaml", "knowledge base index");
  core::WriteFileAtomically(plan_path, language::FormatPlanFile(plan.file));
  auto it = std::find_if(index_.plans.begin(), index_.plans.end(),
                         [&](const KnowledgeEntry& e) { return e.name == plan.entry.name; });
  if (it != index_.plans.end()) {
    *it = plan.entry;
  } else {
    index_.plans.push_back(plan.entry);
  }
  core::SaveYamlFile(index_, index_path);
}

language::PlanFile KnowledgeBase::Load(const std::string& name) const {
  const KnowledgeEntry* e = Find(name);
  if (!e) {
    throw DataError(fmt::format("knowledge base {}: no plan named '{}'", directory_, name));
  }
  const std::string path = core::JoinUnder(directory_, e->file, "knowledge base plan");
  return language::ParsePlanFile(core::ReadFile(path), path);
}

language::PlanFile KnowledgeBase::Library() const {
  language::PlanFile out;
  for (const auto& e : index_.plans) {
    for (auto& p : Load(e.name).plans) out.plans.push_back(std::move(p));
  }
  return out;
}

Operator KnowledgeBase::Macro(const std::string& name) const {
  const language::PlanFile file = Load(name);
  const Operator& plan = file.plans.front();
  std::vector<Term> args;
  for (const auto& p : plan.params) args.push_back(Term::Variable(p));
  Operator call = Operator::Call(name, std::move(args));
  call.pre = plan.pre;
  call.post = plan.post;
  return call;
}

}  // namespace rpd::induction
