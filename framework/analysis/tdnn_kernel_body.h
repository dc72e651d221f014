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
  float* z1;   // hidden x (kTT * 16): layer-1 pre-activations of a block of tiles
  float* a;    // hidden x 16: activations of one tile
  float* z2;   // outputs x 16: output pre-activations, then activations, of one tile
  float* d2;   // outputs x 16
  float* gb1;  // hidden x 16: lane partial sums of the b1 gradient
  float* gw2;  // (outputs * hidden) x 16
  float* gb2;  // outputs x 16
  float* d1;   // hidden x (tiles * 16): dLoss / dz1 (training)
  long ld1;
};

inline std::size_t ScratchFloatsFor(const TdnnKernelNet& n, long tiles) {
  const long h = n.hidden, k = n.outputs;
  return static_cast<std::size_t>(kL + h * kTT * kL + h * kL + 2 * k * kL + h * kL + k * h * kL +
                                  k * kL + h * tiles * kL);
}

inline Scratch LayOut(const TdnnKernelNet& n, long tiles, float* raw) {
  const long h = n.hidden, k = n.outputs;
  Scratch s;
  float* p = AlignUp(raw);
  s.z1 = p;
  p += h * kTT * kL;
  s.a = p;
  p += h * kL;
  s.z2 = p;
  p += k * kL;
  s.d2 = p;
  p += k * kL;
  s.gb1 = p;
  p += h * kL;
  s.gw2 = p;
  p += k * h * kL;
  s.gb2 = p;
  p += k * kL;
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

// ---- one tile after layer 1: activations, outputs

// a = tanh(z1) of the tile whose pre-activations start at z1 (row stride kTT * 16); z2 = b2 + W2 a
inline void TileOutputs(const TdnnKernelNet& n, const float* z1, const Scratch& s) {
  for (int h = 0; h < n.hidden; ++h) Store(s.a + h * kL, Tanh(Load(z1 + h * kTT * kL)));
  for (int k = 0; k < n.outputs; ++k) {
    V acc = Set1(n.b2[k]);
    for (int h = 0; h < n.hidden; ++h) {
      acc = Fma(Set1(n.w2[k + static_cast<long>(n.outputs) * h]), Load(s.a + h * kL), acc);
    }
    Store(s.z2 + k * kL, acc);
  }
}

// output activations in place of s.z2 (sigmoid per output, or softmax over the outputs)
inline void TileActivate(const TdnnKernelNet& n, const Scratch& s) {
  if (!n.softmax) {
    for (int k = 0; k < n.outputs; ++k) Store(s.z2 + k * kL, Sigmoid(Load(s.z2 + k * kL)));
    return;
  }
  V m = Load(s.z2);
  for (int k = 1; k < n.outputs; ++k) m = Max(m, Load(s.z2 + k * kL));
  V sum = Zero();
  for (int k = 0; k < n.outputs; ++k) {
    const V e = Exp(Sub(Load(s.z2 + k * kL), m));
    Store(s.z2 + k * kL, e);
    sum = Add(sum, e);
  }
  for (int k = 0; k < n.outputs; ++k) Store(s.z2 + k * kL, Div(Load(s.z2 + k * kL), sum));
}

// backward through the outputs and the tanh of tile i: d2 = weight (p - y), the lane partial sums
// of the b2, W2 and b1 gradients, and d1 = (W2^T d2) (1 - a^2) into s.d1
inline void TileBackward(const TdnnKernelNet& n, const TdnnKernelTargets& tg, long i,
                         const Scratch& s) {
  const V w = Load(tg.weight + i * kL);
  for (int k = 0; k < n.outputs; ++k) {
    const V d2 = Mul(Sub(Load(s.z2 + k * kL), Load(tg.y + k * tg.ld + i * kL)), w);
    Store(s.d2 + k * kL, d2);
    Store(s.gb2 + k * kL, Add(Load(s.gb2 + k * kL), d2));
  }
  const V one = Set1(1.0f);
  for (int h = 0; h < n.hidden; ++h) {
    const V a = Load(s.a + h * kL);
    V back = Zero();
    for (int k = 0; k < n.outputs; ++k) {
      const V d2 = Load(s.d2 + k * kL);
      float* g = s.gw2 + (static_cast<long>(k) * n.hidden + h) * kL;
      Store(g, Fma(d2, a, Load(g)));
      back = Fma(Set1(n.w2[k + static_cast<long>(n.outputs) * h]), d2, back);
    }
    const V d1 = Mul(back, Fnma(a, a, one));
    Store(s.d1 + h * s.ld1 + i * kL, d1);
    Store(s.gb1 + h * kL, Add(Load(s.gb1 + h * kL), d1));
  }
}

// ---- layer-1 gradient: gW1[h, 5 d + c] = sum over rows of d1[h] x[5 d + c], from the frames

template <int HB>
void GradW1Block(const TdnnKernelNet& n, const TdnnKernelFrames& fr, const Scratch& s, int h0,
                 int d, float* gw1) {
  V acc[HB][kF];
  for (int j = 0; j < HB; ++j) {
    for (int c = 0; c < kF; ++c) acc[j][c] = Zero();
  }
  const float* base = fr.data + fr.row_begin + n.first_offset + d;
  for (long i = 0; i < fr.tiles; ++i) {
    V dv[HB];
    for (int j = 0; j < HB; ++j) dv[j] = Load(s.d1 + (h0 + j) * s.ld1 + i * kL);
    for (int c = 0; c < kF; ++c) {
      const V f = Load(base + c * fr.stride + i * kL);
      for (int j = 0; j < HB; ++j) acc[j][c] = Fma(dv[j], f, acc[j][c]);
    }
  }
  const long hidden = n.hidden;
  for (int j = 0; j < HB; ++j) {
    for (int c = 0; c < kF; ++c) gw1[h0 + j + hidden * (kF * d + c)] = Hsum(acc[j][c]);
  }
}

template <int HB>
void GradW1BlockOfSize(int size, const TdnnKernelNet& n, const TdnnKernelFrames& fr,
                       const Scratch& s, int h0, int d, float* gw1) {
  if constexpr (HB > 1) {
    if (size < HB) {
      GradW1BlockOfSize<HB - 1>(size, n, fr, s, h0, d, gw1);
      return;
    }
  }
  GradW1Block<HB>(n, fr, s, h0, d, gw1);
}

// ---- the kernels

std::size_t ScratchFloats(const TdnnKernelNet& n, long tiles) { return ScratchFloatsFor(n, tiles); }

// runs fn(tile index, pre-activations of that tile) over all tiles, layer 1 in blocks of kTT
template <typename Fn>
void ForEachTile(const TdnnKernelNet& n, const TdnnKernelFrames& fr, const Scratch& s, Fn&& fn) {
  long i0 = 0;
  for (; i0 + kTT <= fr.tiles; i0 += kTT) {
    Z1Tiles<kTT>(n, fr, i0, s.z1);
    for (int t = 0; t < kTT; ++t) fn(i0 + t, s.z1 + t * kL);
  }
  for (; i0 < fr.tiles; ++i0) {
    Z1Tiles<1>(n, fr, i0, s.z1);
    fn(i0, s.z1);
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
  ForEachTile(n, fr, s, [&](long i, const float* z1) {
    TileOutputs(n, z1, s);
    if (z2_out != nullptr) {
      for (long k = 0; k < outputs; ++k) Store(z2_out + k * ld_out + i * kL, Load(s.z2 + k * kL));
    }
    if (grad == nullptr) return;
    TileActivate(n, s);
    TileBackward(n, tg, i, s);
  });
  if (grad == nullptr) return;
  for (long k = 0; k < outputs; ++k) {
    grad->b2[k] = Hsum(Load(s.gb2 + k * kL));
    for (long h = 0; h < hidden; ++h) {
      grad->w2[k + outputs * h] = Hsum(Load(s.gw2 + (k * hidden + h) * kL));
    }
  }
  for (long h = 0; h < hidden; ++h) grad->b1[h] = Hsum(Load(s.gb1 + h * kL));
  ForHiddenBlocks(n.hidden, kHB2, [&](int h0, int size) {
    for (int d = 0; d < n.delays; ++d) GradW1BlockOfSize<kHB2>(size, n, fr, s, h0, d, grad->w1);
  });
}

void Forward(const TdnnKernelNet& n, const TdnnKernelFrames& fr, float* out, long ld_out,
             float* scratch) {
  const Scratch s = LayOut(n, 0, scratch);
  ForEachTile(n, fr, s, [&](long i, const float* z1) {
    TileOutputs(n, z1, s);
    TileActivate(n, s);
    for (int k = 0; k < n.outputs; ++k) Store(out + k * ld_out + i * kL, Load(s.z2 + k * kL));
  });
}
