#include "framework/dialog/review.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::dialog {

std::string_view EditKindName(EditKind kind) {
  switch (kind) {
    case EditKind::kRelabel:
      return "relabel";
    case EditKind::kInsert:
      return "insert";
    case EditKind::kDelete:
      return "delete";
    case EditKind::kMove:
      return "move";
  }
  return "?";
}

std::string FormatEdit(const SegmentationEdit& e, int proposal_size) {
  switch (e.kind) {
    case EditKind::kRelabel:
      return fmt::format("relabel {} {}", e.index + 1, trace::BoName(e.bo));
    case EditKind::kDelete:
      return fmt::format("delete {}", e.index + 1);
    case EditKind::kInsert:
      return fmt::format("insert {} {} {} {}", e.index + 1, trace::BoName(e.bo), e.first, e.last);
    case EditKind::kMove:
      if (e.index == proposal_size) return fmt::format("move end {}", e.first);
      return fmt::format("move {} {}", e.index + 1, e.first);
  }
  return "?";
}

namespace {

struct Entry {
  trace::BoKind kind;
  int first = 0;
  int last = 0;
  int original = -1;  // the proposal's BO; -1: inserted
};

}  // namespace

std::vector<ReviewItem> ApplyEdits(const std::vector<ReviewItem>& items,
                                   const std::vector<SegmentationEdit>& edits) {
  const int n = static_cast<int>(items.size());
  std::vector<int> relabel(n, -1), deleted(n, -1), move(n + 1, -1);
  std::vector<std::vector<int>> inserts(n + 1);
  const auto fail = [&](int e, const std::string& why) {
    throw DataError(
        fmt::format("segmentation edit {} ({}): {}", e + 1, FormatEdit(edits[e], n), why));
  };
  for (int e = 0; e < static_cast<int>(edits.size()); ++e) {
    const SegmentationEdit& x = edits[e];
    const bool bo_index = x.index >= 0 && x.index < n;
    const bool position = x.index >= 0 && x.index <= n;
    switch (x.kind) {
      case EditKind::kRelabel:
      case EditKind::kDelete: {
        if (!bo_index) fail(e, fmt::format("expected a BO from 1 to {}", n));
        std::vector<int>& slot = x.kind == EditKind::kRelabel ? relabel : deleted;
        if (slot[x.index] >= 0) {
          fail(e, fmt::format("BO {} is already {} by edit {}", x.index + 1,
                              x.kind == EditKind::kRelabel ? "relabelled" : "deleted",
                              slot[x.index] + 1));
        }
        slot[x.index] = e;
        break;
      }
      case EditKind::kMove:
        if (n == 0 || !position) {
          fail(e, fmt::format("expected a boundary: a BO from 1 to {} (its start) or end", n));
        }
        if (move[x.index] >= 0) {
          fail(e, fmt::format("the boundary is already moved by edit {}", move[x.index] + 1));
        }
        if (x.first < 0) fail(e, fmt::format("expected a sample >= 0; got {}", x.first));
        move[x.index] = e;
        break;
      case EditKind::kInsert:
        if (!position) fail(e, fmt::format("expected a position from 1 to {}", n + 1));
        if (x.first < 0 || x.last < x.first) {
          fail(e, fmt::format("expected a span 0 <= FIRST <= LAST; got [{}, {}]", x.first, x.last));
        }
        inserts[x.index].push_back(e);
        break;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (deleted[i] < 0) continue;
    if (relabel[i] >= 0) fail(relabel[i], fmt::format("BO {} is deleted", i + 1));
    if (move[i] >= 0) fail(move[i], fmt::format("BO {} is deleted", i + 1));
  }

  // the result's BOs in order, with their starts
  std::vector<Entry> entries;
  for (int p = 0; p <= n; ++p) {
    for (int e : inserts[p]) entries.push_back({edits[e].bo, edits[e].first, edits[e].last, -1});
    if (p == n || deleted[p] >= 0) continue;
    Entry entry{relabel[p] >= 0 ? edits[relabel[p]].bo : items[p].kind, items[p].first,
                items[p].last, p};
    if (move[p] >= 0) {
      entry.first = edits[move[p]].first;
    } else if (entries.empty()) {
      entry.first = items.front().first;  // the first BO keeps the sequence's start
    } else if (entries.back().original < 0) {
      entry.first = entries.back().last + 1;  // an inserted BO ends where this one starts
    }
    entries.push_back(entry);
  }
  // their ends: where the next begins, but an untouched gap of the proposal stays
  const int k = static_cast<int>(entries.size());
  for (int r = 0; r + 1 < k; ++r) {
    Entry& a = entries[r];
    const Entry& b = entries[r + 1];
    if (a.original < 0) continue;
    // the gap after the proposal's BO before b stays when b keeps its start (that BO is a, or
    // deleted: its samples are a's) and a begins before the gap
    const int before = b.original > 0 ? items[b.original - 1].last : -1;
    if (b.original < 0 || move[b.original] >= 0 || before < a.first || before >= b.first) {
      a.last = b.first - 1;
    } else {
      a.last = before;
    }
  }
  if (k > 0 && n > 0) {
    Entry& z = entries.back();
    if (move[n] >= 0) {
      if (z.original < 0) {
        fail(move[n], "the last BO is inserted: its span gives the end");
      }
      z.last = edits[move[n]].first;
    } else if (z.original >= 0) {
      z.last = items.back().last;  // the last BO keeps the sequence's end
    }
  }
  std::vector<ReviewItem> out;
  out.reserve(k);
  for (int r = 0; r < k; ++r) {
    const Entry& a = entries[r];
    if (a.last < a.first) {
      throw DataError(
          fmt::format("segmentation edits: they leave BO {} of the result ({}) empty: [{}, {}]",
                      r + 1, trace::BoName(a.kind), a.first, a.last));
    }
    if (r > 0 && a.first <= out.back().last) {
      throw DataError(fmt::format(
          "segmentation edits: BO {} of the result ({}, [{}, {}]) overlaps BO {} ([{}, {}])", r + 1,
          trace::BoName(a.kind), a.first, a.last, r, out.back().first, out.back().last));
    }
    out.push_back({a.kind, a.first, a.last});
  }
  return out;
}

int ToleranceSamples(double tolerance_s, double rate_hz) {
  if (!(rate_hz > 0.0) || !(tolerance_s > 0.0)) return 0;
  return static_cast<int>(std::floor(tolerance_s * rate_hz + 1e-9));
}

namespace {

constexpr int kInf = std::numeric_limits<int>::max() / 4;

// the back pointers' memory, kept per thread between reviews: allocating, clearing and faulting
// in a fresh table took a third of a 1,000-BO review (a table above 16 MB is released after use)
std::vector<std::uint8_t>& BackBuffer() {
  thread_local std::vector<std::uint8_t> buffer;
  return buffer;
}
constexpr size_t kKeptBackBuffer = size_t{16} << 20;

// the alignment of a proposal with the truth; states (i, j, f): i proposed and j true BOs
// consumed; f, what the result's last BO is: 0 a proposed BO whose start was accepted (or none
// yet), 1 an inserted BO, 2 a proposed BO whose start was moved. Cells are stored by row i and
// diagonal offset k = j - i - dlo (0 <= k < width).
class Aligner {
 public:
  static constexpr int kStates = 3;

  Aligner(const std::vector<ReviewItem>& p, const std::vector<ReviewItem>& t, int tol)
      : p_(p), t_(t), tol_(tol), n_(static_cast<int>(p.size())), m_(static_cast<int>(t.size())) {
    // what StartOf gives, precomputed for the alignment's inner loop
    earliest_.resize(n_);
    for (int i = 0; i < n_; ++i) {
      earliest_[i] = i > 0 ? std::min(p_[i].first, p_[i - 1].last + 1) : p_[i].first;
    }
    after_insert_.resize(m_);
    for (int j = 0; j < m_; ++j) {
      after_insert_[j] = j > 0 && Accept(t_[j - 1].last + 1, t_[j - 1].last + 1, j);
    }
    first_ok_ = n_ > 0 && m_ > 0 && Accept(p_.front().first, 0, 0);
  }

  // a boundary at x, seen anywhere in [earliest, x] (samples no BO covers are standstills the
  // filter dropped: the plot shows no movement there), within the tolerance of true BO j's
  // start, and x itself in order: after the previous true BO's start, not after BO j's last
  bool Accept(int x, int earliest, int j) const {
    return std::max(earliest, t_[j].first - tol_) <= std::min(x, t_[j].first + tol_) &&
           (j == 0 || x > t_[j - 1].first) && x <= t_[j].last;
  }
  // the start of the result's BO for true BO j from proposed BO i after state f, and the earliest
  // sample it is seen at (as ApplyEdits leaves the gap before it)
  void StartOf(int i, int j, int f, int* x, int* earliest) const {
    if (j == 0) {  // only deletions before: the sequence's start, standstills before it
      *x = p_.front().first;
      *earliest = 0;
    } else if (f == 1) {  // after an inserted BO
      *x = *earliest = t_[j - 1].last + 1;
    } else {
      *x = p_[i].first;
      // the gap after the proposed BO before it stays unless the result's previous BO (moved to
      // true BO j-1's start) begins after that gap's start
      const bool gap = i > 0 && (f == 0 || t_[j - 1].first <= p_[i - 1].last);
      *earliest = gap ? std::min(p_[i].first, p_[i - 1].last + 1) : p_[i].first;
    }
  }
  // the sequence's end at x, seen anywhere from x to the end of the trace (samples after the last
  // BO are standstills, as before the first): accepted unless it lies past the tolerance after
  // the true end (the truth covers the trace to its end) or before the true last BO's start
  bool AcceptEnd() const {
    const int x = p_.back().last;
    return x <= t_.back().last + tol_ && x >= t_.back().first;
  }

  // the cheapest path with at most `band` insertions and deletions; its cost (kInf: none).
  // With a `bound` no cheaper than the optimum, a cell whose cost plus the insertions or deletions
  // still needed to reach the end (|remaining true - remaining proposed BOs|, a lower bound of
  // the rest) exceeds it is dropped: no path of cost <= bound passes there, and a kept cell's
  // cheapest predecessor is kept too (a match keeps that lower bound, an insertion or deletion
  // costs one and changes it by one), so kept cells, their back pointers and the result are
  // those of the unpruned run. Each row is computed only from the previous row's kept cells.
  template <bool kPrune>
  int Run(int band, int bound) {
    const int d0 = m_ - n_;
    const int half = (band - std::abs(d0)) / 2;
    dlo_ = std::min(0, d0) - half;
    width_ = std::max(0, d0) + half - dlo_ + 1;
    // the back pointers of each row's computed cells, rows one after the other: row i holds
    // cells row_k0_[i] .. row_k0_[i] + row_len_[i] - 1 from row_off_[i] on (no cell outside them
    // is on a path; growing the buffer only when a row does not fit keeps it from being cleared
    // for every run)
    row_k0_.assign(n_ + 1, 0);
    row_len_.assign(n_ + 1, 0);
    row_off_.assign(n_ + 1, 0);
    size_t used = 0;
    const size_t row = static_cast<size_t>(width_ + 2);
    std::vector<int> rows(2 * kStates * row, kInf);
    int* prev[kStates];
    int* cur[kStates];
    for (int f = 0; f < kStates; ++f) {
      prev[f] = rows.data() + 1 + f * row;
      cur[f] = rows.data() + 1 + (kStates + f) * row;
    }
    // the previous row's kept cells lie in [plo, phi]
    int plo = 0, phi = -1;
    for (int i = 0; i <= n_; ++i) {
      for (int f = 0; f < kStates; ++f) std::fill(cur[f] - 1, cur[f] + width_ + 1, kInf);
      const int kmin = std::max(0, -i - dlo_), kmax = std::min(width_ - 1, m_ - i - dlo_);
      // a cell takes a match from the cell above (same k), a deletion from the one above right
      // (k + 1), an insertion from its left neighbour: left of plo - 1 nothing reaches
      const int kstart = i == 0 ? kmin : std::max(kmin, plo - 1);
      int lo = kmax + 1, hi = -1;
      const size_t need = static_cast<size_t>(std::max(0, kmax - kstart + 1)) * kStates;
      if (used + need > back_.size()) back_.resize(std::max(2 * back_.size(), used + need));
      std::uint8_t* back = back_.data() + used;
      row_k0_[i] = kstart;
      row_off_[i] = used;
      int klast = kstart - 1;
      for (int k = kstart; k <= kmax; ++k) {
        const int j = i + dlo_ + k;
        klast = k;
        if (i == 0 && j == 0) {
          cur[0][k] = 0;
          lo = hi = k;
          continue;
        }
        int best0 = kInf, best1 = kInf, best2 = kInf;
        int how0 = 0, how1 = 0, how2 = 0;  // 1 + previous state (match, insert), 4 delete
        if (i > 0 && j > 0) {              // match proposed i-1 with true j-1 (StartOf, unrolled)
          const int relabel = p_[i - 1].kind != t_[j - 1].kind;
          bool ok0, ok1, ok2;
          if (j == 1) {
            ok0 = ok2 = first_ok_;
            ok1 = false;  // no insertion before the first true BO
          } else {
            const int x = p_[i - 1].first;
            const int u = t_[j - 1].first;
            const bool order = x > t_[j - 2].first && x <= t_[j - 1].last;
            const bool near = x >= u - tol_ && x <= u + tol_;
            const int e = earliest_[i - 1];
            const bool near_gap = std::max(e, u - tol_) <= std::min(x, u + tol_);
            ok0 = order && near_gap;
            ok2 = order && (t_[j - 2].first <= (i > 1 ? p_[i - 2].last : -kInf) ? near_gap : near);
            ok1 = after_insert_[j - 1];
          }
          const int c0 = prev[0][k] + relabel + !ok0, c1 = prev[1][k] + relabel + !ok1,
                    c2 = prev[2][k] + relabel + !ok2;
          // into state 0 (accepted) or 2 (moved)
          if (ok0 && c0 < best0) best0 = c0, how0 = 1;
          if (!ok0 && c0 < best2) best2 = c0, how2 = 1;
          if (ok1 && c1 < best0) best0 = c1, how0 = 2;
          if (!ok1 && c1 < best2) best2 = c1, how2 = 2;
          if (ok2 && c2 < best0) best0 = c2, how0 = 3;
          if (!ok2 && c2 < best2) best2 = c2, how2 = 3;
        }
        if (j > 0) {  // insert true j-1
          const int i0 = cur[0][k - 1] + 1, i1 = cur[1][k - 1] + 1, i2 = cur[2][k - 1] + 1;
          best1 = i0, how1 = 1;
          if (i1 < best1) best1 = i1, how1 = 2;
          if (i2 < best1) best1 = i2, how1 = 3;
        }
        if (i > 0) {  // delete proposed i-1: the state stays
          if (prev[0][k + 1] + 1 < best0) best0 = prev[0][k + 1] + 1, how0 = 4;
          if (prev[1][k + 1] + 1 < best1) best1 = prev[1][k + 1] + 1, how1 = 4;
          if (prev[2][k + 1] + 1 < best2) best2 = prev[2][k + 1] + 1, how2 = 4;
        }
        // the lower bound of the rest: the insertions or deletions still needed
        const int limit = kPrune ? bound - std::abs((m_ - j) - (n_ - i)) : kInf;
        const int best[kStates] = {best0 <= limit ? best0 : kInf, best1 <= limit ? best1 : kInf,
                                   best2 <= limit ? best2 : kInf};
        const std::uint8_t how[kStates] = {static_cast<std::uint8_t>(how0),
                                           static_cast<std::uint8_t>(how1),
                                           static_cast<std::uint8_t>(how2)};
        for (int f = 0; f < kStates; ++f) {
          cur[f][k] = std::min(best[f], kInf);
          back[(k - kstart) * kStates + f] = how[f];
        }
        if (best[0] < kInf || best[1] < kInf || best[2] < kInf) {
          lo = std::min(lo, k);
          hi = k;
        } else if (k > phi) {
          break;  // right of the previous row's cells only insertions reach, from this cell on
        }
      }
      row_len_[i] = klast - kstart + 1;
      used += static_cast<size_t>(row_len_[i]) * kStates;
      if (hi < lo) return kInf;  // every cell of the row exceeds the bound
      plo = lo, phi = hi;
      for (int f = 0; f < kStates; ++f) std::swap(prev[f], cur[f]);
    }
    const int k = m_ - n_ - dlo_;
    final_state_ = 0;
    int total = kInf;
    for (int f = 0; f < kStates; ++f) {
      if (prev[f][k] >= kInf) continue;
      const int v = prev[f][k] + (f != 1 && !AcceptEnd() ? 1 : 0);
      if (v < total) total = v, final_state_ = f;
    }
    return total;
  }

  // the edits of the last Run's path
  std::vector<SegmentationEdit> Edits() const {
    enum Op { kMatch, kInsertOp, kDeleteOp };
    std::vector<Op> ops;
    int i = n_, j = m_, f = final_state_;
    while (i > 0 || j > 0) {
      const int k = j - i - dlo_;
      RPD_DEMAND(k >= row_k0_[i] && k < row_k0_[i] + row_len_[i],
                 "ReviewEdits: alignment path off the computed cells");
      const int how = back_[row_off_[i] + static_cast<size_t>(k - row_k0_[i]) * kStates + f];
      RPD_DEMAND(how != 0, "ReviewEdits: broken alignment");
      if (how == 4) {
        ops.push_back(kDeleteOp);
        --i;
      } else if (f == 1) {
        ops.push_back(kInsertOp);
        --j, f = how - 1;
      } else {
        ops.push_back(kMatch);
        --i, --j, f = how - 1;
      }
    }
    std::reverse(ops.begin(), ops.end());
    std::vector<SegmentationEdit> out;
    i = j = f = 0;
    for (const Op op : ops) {
      if (op == kMatch) {
        if (p_[i].kind != t_[j].kind) out.push_back({EditKind::kRelabel, i, t_[j].kind, -1, -1});
        int x = 0, earliest = 0;
        StartOf(i, j, f, &x, &earliest);
        const bool ok = Accept(x, earliest, j);
        if (!ok) out.push_back({EditKind::kMove, i, trace::BoKind::kTransfer, t_[j].first, -1});
        ++i, ++j, f = ok ? 0 : 2;
      } else if (op == kInsertOp) {
        out.push_back({EditKind::kInsert, i, t_[j].kind, t_[j].first, t_[j].last});
        ++j, f = 1;
      } else {
        out.push_back({EditKind::kDelete, i, trace::BoKind::kTransfer, -1, -1});
        ++i;
      }
    }
    if (f != 1 && n_ > 0 && !AcceptEnd()) {
      out.push_back({EditKind::kMove, n_, trace::BoKind::kTransfer, t_.back().last, -1});
    }
    return out;
  }

 private:
  const std::vector<ReviewItem>& p_;
  const std::vector<ReviewItem>& t_;
  int tol_, n_, m_;
  int dlo_ = 0, width_ = 1, final_state_ = 0;
  std::vector<int> earliest_;
  std::vector<char> after_insert_;
  bool first_ok_ = false;
  std::vector<std::uint8_t>& back_ = BackBuffer();
  std::vector<int> row_k0_, row_len_;
  std::vector<size_t> row_off_;
};

}  // namespace

std::vector<SegmentationEdit> ReviewEdits(const std::vector<ReviewItem>& proposal,
                                          const std::vector<ReviewItem>& truth, int tolerance) {
  if (truth.empty()) return {};
  Aligner aligner(proposal, truth, std::max(0, tolerance));
  // a path through a cell off the band needs more insertions and deletions than the band holds:
  // when the best path in the band costs no more than the band, it is the best of all
  const int n = static_cast<int>(proposal.size()), m = static_cast<int>(truth.size());
  int band = std::abs(m - n) + 16;
  int cost = aligner.Run<false>(band, kInf);
  if (cost > band) aligner.Run<true>(cost, cost);
  auto edits = aligner.Edits();
  if (BackBuffer().size() > kKeptBackBuffer) std::vector<std::uint8_t>().swap(BackBuffer());
  return edits;
}

namespace internal {
std::vector<SegmentationEdit> ReviewEditsFullTable(const std::vector<ReviewItem>& proposal,
                                                   const std::vector<ReviewItem>& truth,
                                                   int tolerance) {
  if (truth.empty()) return {};
  Aligner aligner(proposal, truth, std::max(0, tolerance));
  const int n = static_cast<int>(proposal.size()), m = static_cast<int>(truth.size());
  aligner.Run<false>(2 * (n + m) + 2, kInf);  // every diagonal from -n to m
  auto edits = aligner.Edits();
  if (BackBuffer().size() > kKeptBackBuffer) std::vector<std::uint8_t>().swap(BackBuffer());
  return edits;
}
}  // namespace internal

EditCounts CountEdits(const std::vector<SegmentationEdit>& edits) {
  EditCounts c{};
  for (const auto& e : edits) ++c[static_cast<int>(e.kind)];
  return c;
}

double ReviewTimeSeconds(const ReviewCost& cost, int proposal_size, const EditCounts& e) {
  return cost.check_s * proposal_size + cost.relabel_s * e[static_cast<int>(EditKind::kRelabel)] +
         cost.insert_s * e[static_cast<int>(EditKind::kInsert)] +
         cost.delete_s * e[static_cast<int>(EditKind::kDelete)] +
         cost.move_s * e[static_cast<int>(EditKind::kMove)];
}

}  // namespace rpd::dialog
