#pragma once

// An index of atoms that finds, for a query atom, every indexed atom it matches (AtomsMatch, with
// the language's tolerances) without comparing all pairs. It is what keeps the normal form and the
// condition algebra near-linear in the number of literals (framework/language/README.md,
// "Normal form and indexes").
//
// Key of an atom: its predicate, arity, the kind of every argument, the names of symbols and
// variables, whether a frame has an orientation, and a cell of every continuous value: each
// coordinate of a position or a frame in cells of kCoordinateCell, each number on the scale
// f(x) = sign(x) log(1 + |x|) in cells of kNumberCell (two numbers that match are at most 1e-9
// apart on that scale). A query looks up every cell its tolerance window touches (usually one, at
// most 2^kMaxKeyedValues) and verifies every candidate with AtomsMatch, so the answer is exactly
// that of comparing with every indexed atom. Continuous values beyond the first kMaxKeyedValues
// of an atom are only verified. Atoms with a non-finite coordinate or number have no key: they
// are compared with every query, and such a query with every indexed atom (a rare, slow, exact
// path).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "framework/language/condition.h"

namespace rpd::language {

class AtomIndex {
 public:
  /// Cell edge for coordinates (metres); the 1 mm tolerance touches a second cell for 1 in 16
  /// values per coordinate.
  static constexpr double kCoordinateCell = 32.0 * kPositionTolerance;
  /// Cell width for numbers on the log scale (the match window there is below 1e-9).
  static constexpr double kNumberCell = 1e-6;
  /// Continuous values (coordinates, numbers) of an atom that enter its key.
  static constexpr int kMaxKeyedValues = 6;

  /// An empty index sized for about `expected` atoms (it grows as needed).
  explicit AtomIndex(size_t expected = 0);

  /// Adds `atom` under `id`. `atom` is referenced, not copied: it must stay alive and unchanged
  /// while the index is used. Ids need not be distinct or ordered.
  void Insert(const Atom* atom, uint32_t id);

  /// Calls fn(id) for every inserted atom that AtomsMatch `query` (in no particular order).
  template <class Fn>
  void ForEachMatch(const Atom& query, Fn&& fn) const {
    Query q(*this, query);
    q.Run([&](const Entry& e) {
      if (AtomsMatch(*e.atom, query)) fn(e.id);
    });
  }

  /// The smallest id among the inserted atoms that match `query`, or kNone.
  uint32_t FirstMatch(const Atom& query) const;
  /// FirstMatch(*atom); when that is kNone, also Insert(atom, id) (one key computation for both).
  uint32_t FirstMatchOrInsert(const Atom* atom, uint32_t id);
  /// True when some inserted atom matches `query` and fn(id) returns true for it.
  template <class Pred>
  bool AnyMatch(const Atom& query, Pred&& pred) const {
    bool found = false;
    Query q(*this, query);
    q.Run([&](const Entry& e) {
      if (!found && pred(e.id) && AtomsMatch(*e.atom, query)) found = true;
    });
    return found;
  }

  static constexpr uint32_t kNone = UINT32_MAX;

  size_t size() const { return size_ + unkeyed_.size(); }

  /// A hash of `atom`'s key with its own cells: identical atoms have equal hashes, matching ones
  /// usually do (not always: a match may lie in a neighbouring cell).
  static uint64_t HashOf(const Atom& atom);

 private:
  struct Entry {
    uint64_t hash = 0;
    const Atom* atom = nullptr;  // nullptr: empty slot
    uint32_t id = 0;
  };

  // the key of an atom: the hash of its discrete parts and its continuous values
  struct Key {
    uint64_t discrete = 0;
    int values = 0;                       // keyed continuous values
    double value[kMaxKeyedValues] = {};   // coordinates as they are, numbers on the log scale
    double cell[kMaxKeyedValues] = {};    // cell width on the value's scale
    double margin[kMaxKeyedValues] = {};  // half the match window there, with slack for rounding
    bool finite = true;                   // every continuous value (keyed or not) finite
  };
  static Key KeyOf(const Atom& atom);
  void InsertWithKey(const Key& key, const Atom* atom, uint32_t id);
  static uint64_t CellHash(uint64_t discrete, const int64_t* cells, int n);

  class Query {
   public:
    Query(const AtomIndex& index, const Atom& atom);
    template <class Visit>
    void Run(Visit&& visit) const {
      if (!key_.finite) {
        for (const Entry& e : index_.slots_) {
          if (e.atom) visit(e);
        }
        for (const Entry& e : index_.unkeyed_) visit(e);
        return;
      }
      for (const Entry& e : index_.unkeyed_) visit(e);
      // every combination of the cells the values' windows touch (an odometer)
      int64_t cells[kMaxKeyedValues];
      const int n = key_.values;
      for (int i = 0; i < n; ++i) cells[i] = low_[i];
      while (true) {
        index_.Probe(CellHash(key_.discrete, cells, n), visit);
        int i = 0;
        for (; i < n; ++i) {
          if (cells[i] < high_[i]) {
            ++cells[i];
            break;
          }
          cells[i] = low_[i];
        }
        if (i == n) break;
      }
    }

    const Key& key() const { return key_; }

   private:
    const AtomIndex& index_;
    Key key_;
    int64_t low_[kMaxKeyedValues] = {};
    int64_t high_[kMaxKeyedValues] = {};
  };

  template <class Visit>
  void Probe(uint64_t hash, Visit& visit) const {
    if (slots_.empty()) return;
    for (size_t s = hash & mask_;; s = (s + 1) & mask_) {
      const Entry& e = slots_[s];
      if (!e.atom) return;
      if (e.hash == hash) visit(e);
    }
  }
  void Grow();

  std::vector<Entry> slots_;    // open addressing, linear probing; size a power of two
  std::vector<Entry> unkeyed_;  // atoms with a non-finite value
  size_t mask_ = 0;
  size_t size_ = 0;
};

/// Ids at positions, found by the neighbourhood of a position: the space atoms that may overlap
/// one at p under MatchOptions::space_reach are those within the reach of p along every axis.
class SpaceGrid {
 public:
  /// Cells of edge `cell` metres; infinity (or not positive): one cell, every query visits all.
  explicit SpaceGrid(double cell = std::numeric_limits<double>::infinity());

  void Insert(const Eigen::Vector3d& p, uint32_t id);

  /// Calls fn(id) for every inserted id whose position may lie within `reach` of p along every
  /// axis (a superset: whole cells, and every id when reach exceeds the cell or is not finite).
  template <class Fn>
  void ForEachNear(const Eigen::Vector3d& p, double reach, Fn&& fn) const {
    for (uint32_t id : unplaced_) fn(id);
    if (!gridded_ || !(reach <= cell_) || !p.allFinite()) {
      for (const auto& [key, ids] : cells_) {
        for (uint32_t id : ids) fn(id);
      }
      return;
    }
    int64_t lo[3], hi[3];
    for (int i = 0; i < 3; ++i) {
      lo[i] = CellOf(p[i] - reach);
      hi[i] = CellOf(p[i] + reach);
    }
    for (int64_t x = lo[0]; x <= hi[0]; ++x) {
      for (int64_t y = lo[1]; y <= hi[1]; ++y) {
        for (int64_t z = lo[2]; z <= hi[2]; ++z) {
          const auto it = cells_.find(Key(x, y, z));
          if (it == cells_.end()) continue;
          for (uint32_t id : it->second) fn(id);
        }
      }
    }
  }

 private:
  int64_t CellOf(double v) const;
  static uint64_t Key(int64_t x, int64_t y, int64_t z);

  double cell_;
  bool gridded_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;  // (a hash collision only adds ids)
  std::vector<uint32_t> unplaced_;  // ids at non-finite positions: visited by every query
};

/// One conjunction in normal form, changed in place by the condition algebra's operations at the
/// cost of their argument rather than of the conjunction (its literals are indexed). The
/// backward trace subtracts every group's postcondition from one growing conjunction and conjoins
/// the group's precondition in front of it; with Condition values each step costs the whole
/// conjunction. Each operation gives exactly, literal for literal, what the Condition operation
/// in its comment gives (cross-checked in tests/language/condition_index_test.cc).
class IndexedConjunction {
 public:
  /// From a condition of at most one disjunct (true, false or one conjunction); demands that.
  /// `space_reach`: the MatchOptions::space_reach the operations will be given (space atoms are
  /// gridded by it; an operation given a larger reach compares every pair).
  explicit IndexedConjunction(const Condition& condition = Condition::True(),
                              double space_reach = std::numeric_limits<double>::infinity());
  // the index points into items_: moving keeps those addresses, copying would not
  IndexedConjunction(const IndexedConjunction&) = delete;
  IndexedConjunction& operator=(const IndexedConjunction&) = delete;
  IndexedConjunction(IndexedConjunction&&) = default;
  IndexedConjunction& operator=(IndexedConjunction&&) = default;

  bool is_false() const { return false_; }
  /// Literals in the conjunction.
  size_t size() const { return alive_count_; }

  /// language::Meets(post, ToCondition(), options).
  bool Meets(const Conjunction& post, const MatchOptions& options) const;
  /// *this = language::Subtract(ToCondition(), post, options). Returns the number of literals
  /// removed (more than zero exactly when Meets(post, options) was true).
  size_t Subtract(const Conjunction& post, const MatchOptions& options);
  /// *this = language::Conjoin(pre, ToCondition()); demands that `pre` has at most one disjunct.
  void ConjoinFront(const Condition& pre);

  /// The conjunction as a condition (false, or one disjunct).
  Condition ToCondition() const;

 private:
  // calls fn(id) for every literal in the conjunction that some literal of post satisfies
  template <class Fn>
  void ForEachSatisfied(const Conjunction& post, const MatchOptions& options, Fn&& fn) const;
  void Push(const Literal& literal);

  bool false_ = false;
  std::deque<Literal> items_;   // every literal ever added (stable addresses for the index)
  std::vector<char> alive_;     // per item: still in the conjunction
  std::vector<uint32_t> seen_;  // per item: the last ConjoinFront that met it
  std::vector<std::pair<size_t, size_t>> blocks_;  // item ranges, oldest first (printed last)
  SpaceGrid spaces_;                               // positive space atoms among the items
  AtomIndex index_;
  size_t alive_count_ = 0;
  uint32_t round_ = 0;
};

}  // namespace rpd::language
