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
    throw DataError(fmt::format("segmentation edit {} ({}): {}", e + 1, FormatEdit(edits[e], n),
                                why));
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
    if (b.original < 0) {
      a.last = b.first - 1;
    } else if (!(b.original == a.original + 1 && move[b.original] < 0 &&
                 items[a.original].last >= a.first)) {
      a.last = b.first - 1;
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
      throw DataError(fmt::format(
          "segmentation edits: they leave BO {} of the result ({}) empty: [{}, {}]", r + 1,
          trace::BoName(a.kind), a.first, a.last));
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

// the alignment of a proposal with the truth; states (i, j, f): i proposed and j true BOs
// consumed, f = 1 when the last BO of the result so far is an inserted one. Cells are stored by
// row i and diagonal offset k = j - i - dlo (0 <= k < width).
class Aligner {
 public:
  Aligner(const std::vector<ReviewItem>& p, const std::vector<ReviewItem>& t, int tol)
      : p_(p), t_(t), tol_(tol), n_(static_cast<int>(p.size())), m_(static_cast<int>(t.size())) {
    // the window of accepted starts of true BO j: within the tolerance, after the previous true
    // BO's start, not after its own last sample (so that the result stays in order)
    lo_.resize(m_);
    hi_.resize(m_);
    after_insert_.resize(m_);
    for (int j = 0; j < m_; ++j) {
      lo_[j] = std::max(t_[j].first - tol_, j > 0 ? t_[j - 1].first + 1 : -kInf);
      hi_[j] = std::min(t_[j].first + tol_, t_[j].last);
      after_insert_[j] = j > 0 && Accept(t_[j - 1].last + 1, j);
    }
  }

  // the result's boundary before true BO j when it comes from a proposed BO i (in state f)
  int StartOf(int i, int j, int f) const {
    if (j == 0) return p_.front().first;  // only deletions before: the sequence's start
    if (f) return t_[j - 1].last + 1;     // after an inserted BO
    return p_[i].first;
  }
  bool Accept(int x, int j) const { return x >= lo_[j] && x <= hi_[j]; }
  bool AcceptEnd() const {
    const int x = p_.back().last;
    return std::abs(x - t_.back().last) <= tol_ && x >= t_.back().first;
  }

  // the cheapest path with at most `band` insertions and deletions; its cost (kInf: none)
  int Run(int band) {
    const int d0 = m_ - n_;
    const int half = (band - std::abs(d0)) / 2;
    dlo_ = std::min(0, d0) - half;
    width_ = std::max(0, d0) + half - dlo_ + 1;
    back_.assign(static_cast<size_t>(n_ + 1) * width_, 0);
    // two rows of costs (f = 0, f = 1), with a sentinel on either side
    std::vector<int> rows(4 * static_cast<size_t>(width_ + 2), kInf);
    int* prev0 = rows.data() + 1;
    int* prev1 = prev0 + (width_ + 2);
    int* cur0 = prev1 + (width_ + 2);
    int* cur1 = cur0 + (width_ + 2);
    const int s0 = n_ > 0 ? p_.front().first : 0;
    for (int i = 0; i <= n_; ++i) {
      std::fill(cur0 - 1, cur0 + width_ + 1, kInf);
      std::fill(cur1 - 1, cur1 + width_ + 1, kInf);
      const int kmin = std::max(0, -i - dlo_), kmax = std::min(width_ - 1, m_ - i - dlo_);
      std::uint8_t* back = back_.data() + static_cast<size_t>(i) * width_;
      int k = kmin;
      if (i == 0) {
        // the first row: only insertions (after the start state)
        for (; k <= kmax; ++k) {
          if (dlo_ + k == 0) {
            cur0[k] = 0;
            continue;
          }
          const bool from0 = cur0[k - 1] <= cur1[k - 1];
          cur1[k] = std::min(cur0[k - 1], cur1[k - 1]) + 1;
          back[k] = static_cast<std::uint8_t>((from0 ? 1 : 2) << 2);
        }
      } else {
        if (k <= kmax && i + dlo_ + k == 0) {
          // j = 0: only deletions of leading proposed BOs
          cur0[k] = prev0[k + 1] + 1;
          back[k] = 3;
          ++k;
        }
        const ReviewItem& pi = p_[i - 1];
        for (; k <= kmax; ++k) {
          const int j = i + dlo_ + k;  // >= 1
          const ReviewItem& tj = t_[j - 1];
          const int relabel = pi.kind != tj.kind;
          const int x = j == 1 ? s0 : pi.first;
          const int miss = (x < lo_[j - 1]) | (x > hi_[j - 1]);
          // f = 0: a match of proposed i-1 with true j-1 (after f' = 0 or 1), or a deletion
          int best0 = prev0[k] + relabel + miss;
          int how0 = 1;
          const int v1 = prev1[k] + relabel + (after_insert_[j - 1] ? 0 : 1);
          how0 = v1 < best0 ? 2 : how0;
          best0 = std::min(best0, v1);
          const int d0 = prev0[k + 1] + 1;
          how0 = d0 < best0 ? 3 : how0;
          best0 = std::min(best0, d0);
          // f = 1: an insertion of true j-1 (after f' = 0 or 1), or a deletion after one
          int best1 = cur0[k - 1] + 1;
          int how1 = 1;
          const int i1 = cur1[k - 1] + 1;
          how1 = i1 < best1 ? 2 : how1;
          best1 = std::min(best1, i1);
          const int d1 = prev1[k + 1] + 1;
          how1 = d1 < best1 ? 3 : how1;
          best1 = std::min(best1, d1);
          cur0[k] = std::min(best0, kInf);
          cur1[k] = std::min(best1, kInf);
          back[k] = static_cast<std::uint8_t>(how0 | (how1 << 2));
        }
      }
      std::swap(prev0, cur0);
      std::swap(prev1, cur1);
    }
    // prev: row n
    const int k = m_ - n_ - dlo_;
    final_flag_ = 0;
    int total = kInf;
    if (prev0[k] < kInf) total = prev0[k] + (AcceptEnd() ? 0 : 1);
    if (prev1[k] < total) total = prev1[k], final_flag_ = 1;
    return total;
  }

  // the edits of the last Run's path
  std::vector<SegmentationEdit> Edits() const {
    enum Op { kMatch, kInsertOp, kDeleteOp };
    std::vector<Op> ops;
    int i = n_, j = m_, f = final_flag_;
    while (i > 0 || j > 0) {
      const std::uint8_t b = back_[static_cast<size_t>(i) * width_ + (j - i - dlo_)];
      const int how = f == 0 ? (b & 3) : (b >> 2);
      RPD_DEMAND(how != 0, "ReviewEdits: broken alignment");
      if (f == 0 && how != 3) {
        ops.push_back(kMatch);
        --i, --j, f = how - 1;
      } else if (f == 1 && how != 3) {
        ops.push_back(kInsertOp);
        --j, f = how - 1;
      } else {
        ops.push_back(kDeleteOp);
        --i;
      }
    }
    std::reverse(ops.begin(), ops.end());
    std::vector<SegmentationEdit> out;
    i = j = f = 0;
    for (const Op op : ops) {
      if (op == kMatch) {
        if (p_[i].kind != t_[j].kind) out.push_back({EditKind::kRelabel, i, t_[j].kind, -1, -1});
        if (!Accept(StartOf(i, j, f), j)) {
          out.push_back({EditKind::kMove, i, trace::BoKind::kTransfer, t_[j].first, -1});
        }
        ++i, ++j, f = 0;
      } else if (op == kInsertOp) {
        out.push_back({EditKind::kInsert, i, t_[j].kind, t_[j].first, t_[j].last});
        ++j, f = 1;
      } else {
        out.push_back({EditKind::kDelete, i, trace::BoKind::kTransfer, -1, -1});
        ++i;
      }
    }
    if (f == 0 && n_ > 0 && !AcceptEnd()) {
      out.push_back({EditKind::kMove, n_, trace::BoKind::kTransfer, t_.back().last, -1});
    }
    return out;
  }

 private:
  const std::vector<ReviewItem>& p_;
  const std::vector<ReviewItem>& t_;
  int tol_, n_, m_;
  std::vector<int> lo_, hi_;
  std::vector<char> after_insert_;
  int dlo_ = 0, width_ = 1, final_flag_ = 0;
  std::vector<std::uint8_t> back_;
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
  int cost = aligner.Run(band);
  if (cost > band) aligner.Run(cost);
  return aligner.Edits();
}

EditCounts CountEdits(const std::vector<SegmentationEdit>& edits) {
  EditCounts c{};
  for (const auto& e : edits) ++c[static_cast<int>(e.kind)];
  return c;
}

double ReviewTimeSeconds(const ReviewCost& cost, int proposal_size, const EditCounts& e) {
  return cost.check_s * proposal_size +
         cost.relabel_s * e[static_cast<int>(EditKind::kRelabel)] +
         cost.insert_s * e[static_cast<int>(EditKind::kInsert)] +
         cost.delete_s * e[static_cast<int>(EditKind::kDelete)] +
         cost.move_s * e[static_cast<int>(EditKind::kMove)];
}

}  // namespace rpd::dialog
