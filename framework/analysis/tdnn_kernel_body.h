// The TDNN kernels, written once over a 16-lane float vector type. Not a normal header: each
// framework/analysis/tdnn_kernels_ISA.cc includes it inside its own anonymous namespace, after
// defining
//
//   struct V;                     16 floats (lane i = row i of a tile)
//   V Zero(); V Set1(float); V Load(const float*); void Store(float*, V);   (unaligned)
//   V Add(V, V); V Sub(V, V); V Mul(V, V); V Div(V, V);  (IEEE, correctly rounded)
//   V Max(V a, V b); V Min(V a, V b);                    (a > b ? a : b, a < b ? a : b)
//   V Fma(V a, V b, V c);   a * b + c      V Fnma(V a, V b, V c);   c - a * b
//   V Abs(V); V CopySign(V magnitude, V sign); V SelectLess(V a, V b, V x, V y);  a < b ? x : y
//   V Round(V);              nearest, ties to even
//   V Pow2(V n);             2^n for integral n in [-126, 127], exactly
//   float Hsum(V);           ((v0..7 + v8..15) -> (0..3 + 4..7) -> (0..1 + 2..3) -> 0 + 1)
//   constexpr int kTT, kHB, kHB2;   register blocking: tiles x hidden units of the layer-1 block,
//                                   hidden units of the W1-gradient block (at most 8, 8, 5)
//
// Everything here is built from those operations in a fixed order, so two paths whose operations
// round alike give bit-identical results (AVX2 and AVX-512 do); the blocking constants change
// which sums are computed together, never the order of any sum.

constexpr int kL = kTdnnLanes;
constexpr int kF = 5;  // features per frame (kNumFeatures)

inline float* AlignUp(float* p) {
  const auto u = reinterpret_cast<std::uintptr_t>(p);
  return reinterpret_cast<float*>((u + 63) & ~static_cast<std::uintptr_t>(63));
}

inline long RoundUp16(long n) { return (n + kL - 1) / kL * kL; }

// ---- elementary functions (our own; Cody-Waite reduction and Taylor polynomials)

// e^x for x in [-87, 88] (clamped outside): x = n ln2 + r, |r| <= ln2 / 2, e^r by its Taylor
// polynomial of degree 7 (truncation below 6e-9 relative)
inline V Exp(V x) {
  x = Min(Max(x, Set1(-87.0f)), Set1(88.0f));
  const V n = Round(Mul(x, Set1(1.44269504088896341f)));
  V r = Fnma(n, Set1(0.693359375f), x);  // ln2 split in a short high part (exact n * hi)
  r = Fnma(n, Set1(-2.12194440e-4f), r);
  V p = Set1(1.0f / 5040);
  p = Fma(p, r, Set1(1.0f / 720));
  p = Fma(p, r, Set1(1.0f / 120));
  p = Fma(p, r, Set1(1.0f / 24));
  p = Fma(p, r, Set1(1.0f / 6));
  p = Fma(p, r, Set1(0.5f));
  p = Fma(p, r, Set1(1.0f));
  p = Fma(p, r, Set1(1.0f));
  return Mul(p, Pow2(n));
}

// tanh: |x| < 0.4 its odd Taylor polynomial to x^13 (truncation below 4e-9 relative), else
// 1 - 2 / (e^(2|x|) + 1) with |x| clamped to 9 (tanh 9 rounds to 1); sign restored
inline V Tanh(V x) {
  const V ax = Abs(x);
  const V one = Set1(1.0f);
  const V t = Exp(Add(Min(ax, Set1(9.0f)), Min(ax, Set1(9.0f))));
  const V big = Sub(one, Div(Set1(2.0f), Add(t, one)));
  const V x2 = Mul(ax, ax);
  V p = Set1(21844.0f / 6081075);
  p = Fma(p, x2, Set1(-1382.0f / 155925));
  p = Fma(p, x2, Set1(62.0f / 2835));
  p = Fma(p, x2, Set1(-17.0f / 315));
  p = Fma(p, x2, Set1(2.0f / 15));
  p = Fma(p, x2, Set1(-1.0f / 3));
  const V small = Fma(Mul(ax, x2), p, ax);
  return CopySign(SelectLess(ax, Set1(0.4f), small, big), x);
}

inline V Sigmoid(V z) { return Div(Set1(1.0f), Add(Set1(1.0f), Exp(Sub(Zero(), z)))); }

// ---- scratch layout (floats, each part a multiple of 16, the whole 64-byte aligned)

struct Scratch {
  float* z1;    // hidden x (kTT * 16): layer-1 pre-activations of a block of tiles
  float* a;     // hidden x 16: activations of one tile
  float* z2;    // outputs x 16: output pre-activations, then activations, of one tile
  float* d2;    // outputs x 16
  float* gb1;   // hidden x 16: lane partial sums of the b1 gradient
  float* gw2;   // (outputs * hidden) x 16
  float* gb2;   // outputs x 16
  float* gacc;  // (delays * kHB2 * 5) x 16: lane partial sums of a block of the W1 gradient
  float* d1;    // hidden x (tiles * 16): dLoss / dz1 (training)
  long ld1;
};

inline std::size_t ScratchFloatsFor(const TdnnKernelNet& n, long tiles) {
  const long h = n.hidden, k = n.outputs;
  return static_cast<std::size_t>(kL + 2 * h * kTT * kL + 2 * k * kTT * kL + h * kL + k * h * kL +
                                  k * kL + n.delays * kHB2 * kF * kL + h * tiles * kL);
}

inline Scratch LayOut(const TdnnKernelNet& n, long tiles, float* raw) {
  const long h = n.hidden, k = n.outputs;
  Scratch s;
  float* p = AlignUp(raw);
  s.z1 = p;
  p += h * kTT * kL;
  s.a = p;
  p += h * kTT * kL;
  s.z2 = p;
  p += k * kTT * kL;
  s.d2 = p;
  p += k * kTT * kL;
  s.gb1 = p;
  p += h * kL;
  s.gw2 = p;
  p += k * h * kL;
  s.gb2 = p;
  p += k * kL;
  s.gacc = p;
  p += n.delays * kHB2 * kF * kL;
  s.d1 = p;
  s.ld1 = tiles * kL;
  return s;
}

// ---- layer 1: z1 = b1 + W1 x over the windows read in place from the frame columns

// hidden units h0 .. h0 + HB - 1 of tiles i0 .. i0 + TT - 1 into z1[h * ldz + t * 16]
template <int TT, int HB>
void Z1Block(const TdnnKernelNet& n, const TdnnKernelFrames& fr, long i0, int h0, float* z1,
             long ldz) {
  V acc[TT][HB];
  for (int j = 0; j < HB; ++j) {
    const V b = Set1(n.b1[h0 + j]);
    for (int t = 0; t < TT; ++t) acc[t][j] = b;
  }
  const float* base = fr.data + fr.row_begin + i0 * kL + n.first_offset;
  const long hidden = n.hidden;
  for (int d = 0; d < n.delays; ++d) {
    for (int c = 0; c < kF; ++c) {
      const float* col = base + c * fr.stride + d;
      V f[TT];
      for (int t = 0; t < TT; ++t) f[t] = Load(col + t * kL);
      const float* w = n.w1 + h0 + hidden * (kF * d + c);
      for (int j = 0; j < HB; ++j) {
        const V wj = Set1(w[j]);
        for (int t = 0; t < TT; ++t) acc[t][j] = Fma(wj, f[t], acc[t][j]);
      }
    }
  }
  for (int j = 0; j < HB; ++j) {
    for (int t = 0; t < TT; ++t) Store(z1 + (h0 + j) * ldz + t * kL, acc[t][j]);
  }
}

template <int TT, int HB>
void Z1BlockOfSize(int size, const TdnnKernelNet& n, const TdnnKernelFrames& fr, long i0, int h0,
                   float* z1, long ldz) {
  if constexpr (HB > 1) {
    if (size < HB) {
      Z1BlockOfSize<TT, HB - 1>(size, n, fr, i0, h0, z1, ldz);
      return;
    }
  }
  Z1Block<TT, HB>(n, fr, i0, h0, z1, ldz);
}

// the hidden units split into near-equal blocks of at most `most` (10 -> 5 + 5, 9 -> 5 + 4)
template <typename Fn>
void ForHiddenBlocks(int hidden, int most, Fn&& fn) {
  const int blocks = (hidden + most - 1) / most;
  int h0 = 0;
  for (int b = 0; b < blocks; ++b) {
    const int size = hidden / blocks + (b < hidden % blocks ? 1 : 0);
    fn(h0, size);
    h0 += size;
  }
}

template <int TT>
void Z1Tiles(const TdnnKernelNet& n, const TdnnKernelFrames& fr, long i0, float* z1) {
  ForHiddenBlocks(n.hidden, kHB, [&](int h0, int size) {
    Z1BlockOfSize<TT, kHB>(size, n, fr, i0, h0, z1, kTT * kL);
  });
}

// ---- a block of tiles after layer 1: activations, outputs, backward (tile t of the block in
// columns t * 16 of each [unit][kTT * 16] scratch row; the TT tiles' chains interleave)

constexpr long kLd = kTT * kL;  // row stride of the block scratch

// a = tanh(z1); z2 = b2 + W2 a (the sum in hidden-unit order)
template <int TT>
void BlockOutputs(const TdnnKernelNet& n, const Scratch& s) {
  for (int h = 0; h < n.hidden; ++h) {
    for (int t = 0; t < TT; ++t) Store(s.a + h * kLd + t * kL, Tanh(Load(s.z1 + h * kLd + t * kL)));
  }
  for (int k = 0; k < n.outputs; ++k) {
    V acc[TT];
    for (int t = 0; t < TT; ++t) acc[t] = Set1(n.b2[k]);
    for (int h = 0; h < n.hidden; ++h) {
      const V w = Set1(n.w2[k + static_cast<long>(n.outputs) * h]);
      for (int t = 0; t < TT; ++t) acc[t] = Fma(w, Load(s.a + h * kLd + t * kL), acc[t]);
    }
    for (int t = 0; t < TT; ++t) Store(s.z2 + k * kLd + t * kL, acc[t]);
  }
}

// output activations in place of s.z2 (sigmoid per output, or softmax over the outputs)
template <int TT>
void BlockActivate(const TdnnKernelNet& n, const Scratch& s) {
  for (int t = 0; t < TT; ++t) {
    float* z2 = s.z2 + t * kL;
    if (!n.softmax) {
      for (int k = 0; k < n.outputs; ++k) Store(z2 + k * kLd, Sigmoid(Load(z2 + k * kLd)));
      continue;
    }
    V m = Load(z2);
    for (int k = 1; k < n.outputs; ++k) m = Max(m, Load(z2 + k * kLd));
    V sum = Zero();
    for (int k = 0; k < n.outputs; ++k) {
      const V e = Exp(Sub(Load(z2 + k * kLd), m));
      Store(z2 + k * kLd, e);
      sum = Add(sum, e);
    }
    for (int k = 0; k < n.outputs; ++k) Store(z2 + k * kLd, Div(Load(z2 + k * kLd), sum));
  }
}

// backward through the outputs and the tanh of tiles i0 .. i0 + TT - 1: d2 = weight (p - y), the
// lane partial sums of the b2, W2 and b1 gradients (tile after tile), and d1 = (W2^T d2)
// (1 - a^2) into s.d1
template <int TT>
void BlockBackward(const TdnnKernelNet& n, const TdnnKernelTargets& tg, long i0, const Scratch& s) {
  for (int k = 0; k < n.outputs; ++k) {
    V gb2 = Load(s.gb2 + k * kL);
    for (int t = 0; t < TT; ++t) {
      const long i = i0 + t;
      const V d2 = Mul(Sub(Load(s.z2 + k * kLd + t * kL), Load(tg.y + k * tg.ld + i * kL)),
                       Load(tg.weight + i * kL));
      Store(s.d2 + k * kLd + t * kL, d2);
      gb2 = Add(gb2, d2);
    }
    Store(s.gb2 + k * kL, gb2);
  }
  const V one = Set1(1.0f);
  for (int h = 0; h < n.hidden; ++h) {
    V a[TT], back[TT];
    for (int t = 0; t < TT; ++t) {
      a[t] = Load(s.a + h * kLd + t * kL);
      back[t] = Zero();
    }
    for (int k = 0; k < n.outputs; ++k) {
      float* g = s.gw2 + (static_cast<long>(k) * n.hidden + h) * kL;
      V gw2 = Load(g);
      const V w = Set1(n.w2[k + static_cast<long>(n.outputs) * h]);
      for (int t = 0; t < TT; ++t) {
        const V d2 = Load(s.d2 + k * kLd + t * kL);
        gw2 = Fma(d2, a[t], gw2);
        back[t] = Fma(w, d2, back[t]);
      }
      Store(g, gw2);
    }
    V gb1 = Load(s.gb1 + h * kL);
    for (int t = 0; t < TT; ++t) {
      const V d1 = Mul(back[t], Fnma(a[t], a[t], one));
      Store(s.d1 + h * s.ld1 + (i0 + t) * kL, d1);
      gb1 = Add(gb1, d1);
    }
    Store(s.gb1 + h * kL, gb1);
  }
}

// ---- layer-1 gradient: gW1[h, 5 d + c] = sum over rows of d1[h] x[5 d + c], from the frames

// tiles are taken in chunks whose d1 and frames (~20 KB) stay in the L1 cache while every delay
// reads them; the accumulators of all delays wait in s.gacc between chunks (the sums run over the
// tiles in order all the same)
constexpr long kChunkTiles = 32;

template <int HB>
void GradW1Block(const TdnnKernelNet& n, const TdnnKernelFrames& fr, const Scratch& s, int h0,
                 float* gw1) {
  for (long q = 0; q < static_cast<long>(n.delays) * HB * kF * kL; ++q) s.gacc[q] = 0;
  for (long c0 = 0; c0 < fr.tiles; c0 += kChunkTiles) {
    const long c1 = c0 + kChunkTiles < fr.tiles ? c0 + kChunkTiles : fr.tiles;
    for (int d = 0; d < n.delays; ++d) {
      float* mem = s.gacc + static_cast<long>(d) * HB * kF * kL;
      V acc[HB][kF];
      for (int j = 0; j < HB; ++j) {
        for (int c = 0; c < kF; ++c) acc[j][c] = Load(mem + (j * kF + c) * kL);
      }
      const float* base = fr.data + fr.row_begin + n.first_offset + d;
      for (long i = c0; i < c1; ++i) {
        V dv[HB];
        for (int j = 0; j < HB; ++j) dv[j] = Load(s.d1 + (h0 + j) * s.ld1 + i * kL);
        for (int c = 0; c < kF; ++c) {
          const V f = Load(base + c * fr.stride + i * kL);
          for (int j = 0; j < HB; ++j) acc[j][c] = Fma(dv[j], f, acc[j][c]);
        }
      }
      for (int j = 0; j < HB; ++j) {
        for (int c = 0; c < kF; ++c) Store(mem + (j * kF + c) * kL, acc[j][c]);
      }
    }
  }
  const long hidden = n.hidden;
  for (int d = 0; d < n.delays; ++d) {
    const float* mem = s.gacc + static_cast<long>(d) * HB * kF * kL;
    for (int j = 0; j < HB; ++j) {
      for (int c = 0; c < kF; ++c) {
        gw1[h0 + j + hidden * (kF * d + c)] = Hsum(Load(mem + (j * kF + c) * kL));
      }
    }
  }
}

template <int HB>
void GradW1BlockOfSize(int size, const TdnnKernelNet& n, const TdnnKernelFrames& fr,
                       const Scratch& s, int h0, float* gw1) {
  if constexpr (HB > 1) {
    if (size < HB) {
      GradW1BlockOfSize<HB - 1>(size, n, fr, s, h0, gw1);
      return;
    }
  }
  GradW1Block<HB>(n, fr, s, h0, gw1);
}

// ---- the kernels

std::size_t ScratchFloats(const TdnnKernelNet& n, long tiles) { return ScratchFloatsFor(n, tiles); }

// runs fn.template operator()<TT>(first tile) over blocks of kTT tiles (then single tiles), with
// the block's layer-1 pre-activations in s.z1
template <typename Fn>
void ForEachBlock(const TdnnKernelNet& n, const TdnnKernelFrames& fr, const Scratch& s, Fn&& fn) {
  long i0 = 0;
  for (; i0 + kTT <= fr.tiles; i0 += kTT) {
    Z1Tiles<kTT>(n, fr, i0, s.z1);
    fn.template operator()<kTT>(i0);
  }
  for (; i0 < fr.tiles; ++i0) {
    Z1Tiles<1>(n, fr, i0, s.z1);
    fn.template operator()<1>(i0);
  }
}

void LossAndGradient(const TdnnKernelNet& n, const TdnnKernelFrames& fr,
                     const TdnnKernelTargets& tg, float* z2_out, long ld_out, TdnnKernelGrad* grad,
                     float* scratch) {
  const Scratch s = LayOut(n, fr.tiles, scratch);
  const long hidden = n.hidden, outputs = n.outputs;
  for (long q = 0; q < hidden * kL; ++q) s.gb1[q] = 0;
  for (long q = 0; q < outputs * hidden * kL; ++q) s.gw2[q] = 0;
  for (long q = 0; q < outputs * kL; ++q) s.gb2[q] = 0;
  ForEachBlock(n, fr, s, [&]<int TT>(long i0) {
    BlockOutputs<TT>(n, s);
    if (z2_out != nullptr) {
      for (long k = 0; k < outputs; ++k) {
        for (int t = 0; t < TT; ++t) {
          Store(z2_out + k * ld_out + (i0 + t) * kL, Load(s.z2 + k * kLd + t * kL));
        }
      }
    }
    if (grad == nullptr) return;
    BlockActivate<TT>(n, s);
    BlockBackward<TT>(n, tg, i0, s);
  });
  if (grad == nullptr) return;
  for (long k = 0; k < outputs; ++k) {
    grad->b2[k] = Hsum(Load(s.gb2 + k * kL));
    for (long h = 0; h < hidden; ++h) {
      grad->w2[k + outputs * h] = Hsum(Load(s.gw2 + (k * hidden + h) * kL));
    }
  }
  for (long h = 0; h < hidden; ++h) grad->b1[h] = Hsum(Load(s.gb1 + h * kL));
  ForHiddenBlocks(n.hidden, kHB2,
                  [&](int h0, int size) { GradW1BlockOfSize<kHB2>(size, n, fr, s, h0, grad->w1); });
}

void Forward(const TdnnKernelNet& n, const TdnnKernelFrames& fr, float* out, long ld_out,
             float* scratch) {
  const Scratch s = LayOut(n, 0, scratch);
  ForEachBlock(n, fr, s, [&]<int TT>(long i0) {
    BlockOutputs<TT>(n, s);
    BlockActivate<TT>(n, s);
    for (int k = 0; k < n.outputs; ++k) {
      for (int t = 0; t < TT; ++t) {
        Store(out + k * ld_out + (i0 + t) * kL, Load(s.z2 + k * kLd + t * kL));
      }
    }
  });
}
