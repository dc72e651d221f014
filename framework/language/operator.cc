#include "framework/language/operator.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::language {

BasicOperation BasicOperation::Motion(trace::BoKind kind, const Frame& source,
                                      const Frame& destination) {
  BasicOperation bo;
  bo.kind = kind;
  bo.source = Term::FrameTerm(source);
  bo.destination = Term::FrameTerm(destination);
  return bo;
}

BasicOperation BasicOperation::Grip(trace::BoKind kind, const Frame& frame, double width_counts) {
  BasicOperation bo;
  bo.kind = kind;
  bo.frame = Term::FrameTerm(frame);
  bo.width_counts = width_counts;
  return bo;
}

BasicOperation BasicOperation::GripObject(trace::BoKind kind, Term object, Condition selection) {
  BasicOperation bo;
  bo.kind = kind;
  bo.object = std::move(object);
  bo.selection = std::move(selection);
  return bo;
}

Operator Operator::Basic(BasicOperation bo) {
  Operator op;
  op.kind = Kind::kBasic;
  op.basic = std::move(bo);
  return op;
}

Operator Operator::If(Condition condition, std::vector<Operator> then_body,
                      std::vector<Operator> else_body) {
  Operator op;
  op.kind = Kind::kIf;
  op.condition = std::move(condition);
  op.body = std::move(then_body);
  op.else_body = std::move(else_body);
  return op;
}

Operator Operator::While(Condition condition, std::vector<Operator> body) {
  Operator op;
  op.kind = Kind::kWhile;
  op.condition = std::move(condition);
  op.body = std::move(body);
  return op;
}

Operator Operator::Repeat(std::vector<Operator> body, Condition until) {
  Operator op;
  op.kind = Kind::kRepeat;
  op.condition = std::move(until);
  op.body = std::move(body);
  return op;
}

Operator Operator::Plan(std::string name, std::vector<Operator> body) {
  Operator op;
  op.kind = Kind::kPlan;
  op.name = std::move(name);
  op.body = std::move(body);
  return op;
}

Operator Operator::Call(std::string name, std::vector<Term> args) {
  Operator op;
  op.kind = Kind::kCall;
  op.name = std::move(name);
  op.args = std::move(args);
  return op;
}

namespace {
template <class T>
bool OptionalEqual(const std::optional<T>& a, const std::optional<T>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || *a == *b;
}
}  // namespace

bool operator==(const BasicOperation& a, const BasicOperation& b) {
  if (a.kind != b.kind) return false;
  if (a.is_motion()) return a.source == b.source && a.destination == b.destination;
  if (!OptionalEqual(a.width_counts, b.width_counts)) return false;
  return OptionalEqual(a.object, b.object) && a.selection == b.selection &&
         OptionalEqual(a.frame, b.frame);
}

bool operator==(const Operator& a, const Operator& b) {
  if (a.kind != b.kind || !(a.pre == b.pre) || !(a.post == b.post)) return false;
  switch (a.kind) {
    case Operator::Kind::kBasic:
      return a.basic == b.basic;
    case Operator::Kind::kIf:
      return a.condition == b.condition && a.body == b.body && a.else_body == b.else_body;
    case Operator::Kind::kWhile:
    case Operator::Kind::kRepeat:
      return a.condition == b.condition && a.body == b.body;
    case Operator::Kind::kPlan:
      return a.name == b.name && a.params == b.params && a.body == b.body;
    case Operator::Kind::kCall:
      return a.name == b.name && a.args == b.args;
  }
  return false;
}

const Operator* PlanFile::Find(std::string_view name) const {
  for (const auto& p : plans) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

namespace {

void CollectCalls(const std::vector<Operator>& body, std::vector<const Operator*>* calls) {
  for (const auto& op : body) {
    if (op.kind == Operator::Kind::kCall) calls->push_back(&op);
    CollectCalls(op.body, calls);
    CollectCalls(op.else_body, calls);
  }
}

using Issues = std::vector<ValidationIssue>;

void Add(Issues* issues, const Operator& at, std::string message) {
  issues->push_back(ValidationIssue{at.line, at.column, std::move(message)});
}

void CheckBasics(const std::string& plan, const std::vector<Operator>& body, Issues* issues) {
  for (const auto& op : body) {
    if (op.kind == Operator::Kind::kBasic) {
      const BasicOperation& bo = op.basic;
      if (bo.is_motion()) {
        for (const Term* t : {&bo.source, &bo.destination}) {
          if (t->kind() != Term::Kind::kFrame && !t->is_variable()) {
            Add(issues, op,
                fmt::format("plan '{}': {}: expected a frame or a variable as source and "
                            "destination",
                            plan, trace::BoName(bo.kind)));
          }
        }
      } else if (!bo.object && !bo.frame && !bo.width_counts) {
        Add(issues, op,
            fmt::format("plan '{}': {}: expected an object, a frame or a width", plan,
                        trace::BoName(bo.kind)));
      }
    }
    CheckBasics(plan, op.body, issues);
    CheckBasics(plan, op.else_body, issues);
  }
}

}  // namespace

std::vector<ValidationIssue> Validate(const PlanFile& file, const std::vector<std::string>& known) {
  Issues issues;
  std::map<std::string, const Operator*> plans;
  for (const auto& p : file.plans) {
    if (p.kind != Operator::Kind::kPlan) {
      Add(&issues, p, "expected only plan definitions at the top level");
      continue;
    }
    if (!plans.emplace(p.name, &p).second) {
      Add(&issues, p, fmt::format("plan '{}' is defined twice", p.name));
    }
    std::set<std::string> params;
    for (const auto& v : p.params) {
      if (!params.insert(v).second) {
        Add(&issues, p, fmt::format("plan '{}': parameter ?{} is listed twice", p.name, v));
      }
    }
  }
  const std::set<std::string> external(known.begin(), known.end());
  std::map<std::string, std::vector<std::string>> edges;
  for (const auto& p : file.plans) {
    if (p.kind != Operator::Kind::kPlan) continue;
    CheckBasics(p.name, p.body, &issues);
    std::vector<const Operator*> calls;
    CollectCalls(p.body, &calls);
    for (const Operator* c : calls) {
      auto it = plans.find(c->name);
      if (it == plans.end()) {
        if (!external.count(c->name)) {
          Add(&issues, *c,
              fmt::format("plan '{}': calls '{}', which is not defined", p.name, c->name));
        }
        continue;
      }
      edges[p.name].push_back(c->name);
      if (it->second->params.size() != c->args.size()) {
        Add(&issues, *c,
            fmt::format("plan '{}': call of '{}': expected {} arguments; got {}", p.name, c->name,
                        it->second->params.size(), c->args.size()));
      }
    }
  }
  // cycles (depth-first search, colours: 0 new, 1 on the stack, 2 done)
  std::map<std::string, int> colour;
  std::function<bool(const std::string&, std::vector<std::string>*)> visit =
      [&](const std::string& n, std::vector<std::string>* path) -> bool {
    colour[n] = 1;
    path->push_back(n);
    for (const auto& m : edges[n]) {
      if (colour[m] == 1) {
        path->push_back(m);
        return true;
      }
      if (colour[m] == 0 && visit(m, path)) return true;
    }
    path->pop_back();
    colour[n] = 2;
    return false;
  };
  for (const auto& p : file.plans) {
    if (colour[p.name] != 0) continue;
    std::vector<std::string> path;
    if (visit(p.name, &path)) {
      std::string chain;
      for (size_t i = 0; i < path.size(); ++i) chain += (i ? " -> " : "") + path[i];
      Add(&issues, p, fmt::format("plans call themselves: {}", chain));
      break;
    }
  }
  return issues;
}

namespace {

Term SubstituteTerm(const Term& t, const Binding& b) {
  if (!t.is_variable()) return t;
  auto it = b.find(t.name());
  return it == b.end() ? t : it->second;
}

void Flatten(const Operator& plan, const PlanFile& library, const Binding& binding,
             std::vector<std::string>* stack, Program* out) {
  if (std::find(stack->begin(), stack->end(), plan.name) != stack->end()) {
    throw rpd::DataError(fmt::format("flatten: plan '{}' calls itself", plan.name));
  }
  stack->push_back(plan.name);
  for (const auto& op : plan.body) {
    switch (op.kind) {
      case Operator::Kind::kBasic: {
        BasicOperation bo = op.basic;
        bo.source = SubstituteTerm(bo.source, binding);
        bo.destination = SubstituteTerm(bo.destination, binding);
        if (bo.object) bo.object = SubstituteTerm(*bo.object, binding);
        if (bo.frame) bo.frame = SubstituteTerm(*bo.frame, binding);
        bo.selection = Substitute(bo.selection, binding);
        if (bo.is_motion() && (bo.source.kind() != Term::Kind::kFrame ||
                               bo.destination.kind() != Term::Kind::kFrame)) {
          throw rpd::DataError(
              fmt::format("flatten: plan '{}': {} has a source or destination that is not a frame",
                          plan.name, trace::BoName(bo.kind)));
        }
        out->push_back(std::move(bo));
        break;
      }
      case Operator::Kind::kCall: {
        const Operator* callee = library.Find(op.name);
        if (!callee) {
          throw rpd::DataError(fmt::format("flatten: plan '{}' calls '{}', which is not defined",
                                           plan.name, op.name));
        }
        if (callee->params.size() != op.args.size()) {
          throw rpd::DataError(
              fmt::format("flatten: plan '{}': call of '{}': expected {} arguments; got {}",
                          plan.name, op.name, callee->params.size(), op.args.size()));
        }
        Binding inner;
        for (size_t i = 0; i < op.args.size(); ++i) {
          inner[callee->params[i]] = SubstituteTerm(op.args[i], binding);
        }
        Flatten(*callee, library, inner, stack, out);
        break;
      }
      default:
        throw rpd::DataError(fmt::format(
            "flatten: plan '{}' holds a branch or loop; sequence it on a world model first",
            plan.name));
    }
  }
  stack->pop_back();
}

}  // namespace

Program FlattenStraightLine(const Operator& plan, const PlanFile& library) {
  Program out;
  std::vector<std::string> stack;
  Flatten(plan, library, Binding{}, &stack, &out);
  return out;
}

}  // namespace rpd::language
