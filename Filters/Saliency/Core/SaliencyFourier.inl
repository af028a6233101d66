// SPDX-License-Identifier: BSD-3-Clause
// §2.1 — the Fourier tile work of SaliencyVoteFourier.cxx, included there twice (baseline and AVX2
// builds of the same code, each in a namespace of its own). Not a public header.

// The transforms of a tile, on row-major buffers of fh rows: unscaled forward (e^{−iωx}), scaled
// inverse. A Hermitian spectrum (that of a real image) is kept as its half-plane (see HalfWidth).
pocketfft::shape_t FFTShape(int rows, int cols)
{
  return { std::size_t(rows), std::size_t(cols) };
}

pocketfft::stride_t FFTStride(const cv::Mat& m)
{
  return { std::ptrdiff_t(m.step[0]), std::ptrdiff_t(m.elemSize()) };
}

// Real fh × fw image → its half-plane spectrum (fh × HalfWidth(fw), complex).
void ForwardReal(const cv::Mat& real, cv::Mat& half)
{
  pocketfft::r2c(FFTShape(real.rows, real.cols), FFTStride(real), FFTStride(half), { 0, 1 },
    pocketfft::FORWARD, real.ptr<float>(), half.ptr<cfloat>(), 1.f, 1);
}

// Complex image → its spectrum, in place.
void ForwardComplex(cv::Mat& data)
{
  cfloat* d = data.ptr<cfloat>();
  pocketfft::c2c(FFTShape(data.rows, data.cols), FFTStride(data), FFTStride(data), { 0, 1 },
    pocketfft::FORWARD, d, d, 1.f, 1);
}

// Half-plane spectrum (destroyed) → the first `rows` rows of its real fh × fw image. The column
// transforms first, so that the row transforms can stop at `rows`.
void InverseReal(cv::Mat& half, cv::Mat& real, int rows)
{
  cfloat* d = half.ptr<cfloat>();
  pocketfft::c2c(FFTShape(half.rows, half.cols), FFTStride(half), FFTStride(half), { 0 },
    pocketfft::BACKWARD, d, d, 1.f, 1);
  pocketfft::c2r(FFTShape(rows, real.cols), FFTStride(half), FFTStride(real), { 1 },
    pocketfft::BACKWARD, static_cast<const cfloat*>(d), real.ptr<float>(),
    1.f / (float(real.cols) * float(half.rows)), 1);
}

// Complex spectrum → the first `rows` rows of its image, in place.
void InverseComplex(cv::Mat& data, int rows)
{
  cfloat* d = data.ptr<cfloat>();
  pocketfft::c2c(FFTShape(data.rows, data.cols), FFTStride(data), FFTStride(data), { 0 },
    pocketfft::BACKWARD, d, d, 1.f, 1);
  pocketfft::c2c(FFTShape(rows, data.cols), FFTStride(data), FFTStride(data), { 1 },
    pocketfft::BACKWARD, d, d, 1.f / (float(data.cols) * float(data.rows)), 1);
}

// Harmonic k = 0 of a tile: f_0 = s + b is real, so F_0 is the half-plane spectrum and
// F_0(−ω) = conj(F_0(ω)). Starts the accumulated spectra:
//   U0(ω) = c0 W_0(ω) F_0(ω),   Z(±ω) = c1 W_2(ω) F_0(±ω).
void FirstHarmonic(const cv::Mat& F0, const cv::Mat& W0, const cv::Mat& W2, float c0, float c1,
  cv::Mat& U0, cv::Mat& Z)
{
  const int fh = Z.rows, fw = Z.cols, hw = HalfWidth(fw);
  const int pairedEnd = (fw + 1) / 2; // columns 1 .. pairedEnd−1 have their mirror outside
  for (int v = 0; v < fh; ++v)
  {
    const int vm = v == 0 ? 0 : fh - v;
    // std::complex<float> is {re, im}: the loops run on floats (GCC vectorises the first).
    const float* F = F0.ptr<float>(v);
    bool conjugate;
    const float* Wa = reinterpret_cast<const float*>(KernelRow(W0, v, fh, conjugate));
    const float* Wb = reinterpret_cast<const float*>(KernelRow(W2, v, fh, conjugate));
    const float s = conjugate ? -1.f : 1.f; // the kernels' imaginary parts' sign
    float* U = U0.ptr<float>(v);
    float* Zp = Z.ptr<float>(v);
    cfloat* Zm = Z.ptr<cfloat>(vm);
    for (int u = 0; u < hw; ++u)
    {
      const float fr = F[2 * u], fi = F[2 * u + 1];
      const float ar = Wa[2 * u], ai = s * Wa[2 * u + 1], br = Wb[2 * u], bi = s * Wb[2 * u + 1];
      U[2 * u] = c0 * (fr * ar - fi * ai);
      U[2 * u + 1] = c0 * (fr * ai + fi * ar);
      Zp[2 * u] = c1 * (fr * br - fi * bi);
      Zp[2 * u + 1] = c1 * (fr * bi + fi * br);
    }
    for (int u = 1; u < pairedEnd; ++u)
    {
      const float fr = F[2 * u], fi = -F[2 * u + 1]; // conj
      const float br = Wb[2 * u], bi = s * Wb[2 * u + 1];
      Zm[fw - u] = cfloat(c1 * (fr * br - fi * bi), c1 * (fr * bi + fi * br));
    }
  }
}

// Harmonic k ≥ 1 of a tile: adds the terms of F_k and of F_{−k}(ω) = conj(F_k(−ω)). Every
// kernel is even, so the cells ω and −ω are updated together from the four numbers F_k(±ω) and
// W(ω), over the half-plane of the kernels:
//   U0(ω)  += cU (F(ω) Wu + conj(F(−ω) Wu))       (U0 is Hermitian: its half-plane only)
//   Z(ω)   += cZp F(ω) Wp + cZm conj(F(−ω) Wm)
//   Z(−ω)  += cZp F(−ω) Wp + cZm conj(F(ω) Wm)
// One pass over the accumulators per harmonic; F(−ω) and Z(−ω) of a row are gathered into /
// scattered from reversed copies, so that the main loop runs straight and vectorises.
void AccumulateHarmonic(const cv::Mat& Fk, const cv::Mat& Wu, const cv::Mat& Wp, const cv::Mat& Wm,
  float cU, float cZp, float cZm, TileBuffers& b)
{
  const int fh = Fk.rows, fw = Fk.cols, hw = HalfWidth(fw);
  b.MirrorF.resize(hw);
  b.MirrorZ.resize(hw);
  cfloat* MF = b.MirrorF.data();
  cfloat* MZ = b.MirrorZ.data();
  for (int v = 0; v < fh; ++v)
  {
    const int vm = v == 0 ? 0 : fh - v;
    const cfloat* F = Fk.ptr<cfloat>(v);
    const cfloat* Fm = Fk.ptr<cfloat>(vm);
    bool conjugate;
    const cfloat* WU = KernelRow(Wu, v, fh, conjugate);
    const cfloat* WP = KernelRow(Wp, v, fh, conjugate);
    const cfloat* WM = KernelRow(Wm, v, fh, conjugate);
    const float s = conjugate ? -1.f : 1.f; // the kernels' imaginary parts' sign
    cfloat* U = b.U0.ptr<cfloat>(v);
    cfloat* Zp = b.Z.ptr<cfloat>(v);
    cfloat* Zm = b.Z.ptr<cfloat>(vm);
    MF[0] = Fm[0];
    for (int u = 1; u < hw; ++u)
    {
      MF[u] = Fm[fw - u];
    }
    // In floats ({re, im} pairs). With W = p + iq:
    //   a W + conj(m W) = p (a + conj m) + i q (a − conj m).
    {
      int u = 0;
#if CV_SIMD128
      // Four cells at a time, re and im deinterleaved (OpenCV's universal intrinsics); the
      // scalar loop below does the same for the rest of the row.
      using cv::v_float32x4;
      const v_float32x4 vU = cv::v_setall_f32(cU), vP = cv::v_setall_f32(cZp),
                        vM = cv::v_setall_f32(cZm), vS = cv::v_setall_f32(s);
      for (; u + 4 <= hw; u += 4)
      {
        v_float32x4 ar, ai, mr, mi, p, q, pr, pi, nr, ni, ur, ui, zr, zi;
        cv::v_load_deinterleave(reinterpret_cast<const float*>(F + u), ar, ai);
        cv::v_load_deinterleave(reinterpret_cast<const float*>(MF + u), mr, mi);
        cv::v_load_deinterleave(reinterpret_cast<const float*>(WU + u), p, q);
        cv::v_load_deinterleave(reinterpret_cast<const float*>(WP + u), pr, pi);
        cv::v_load_deinterleave(reinterpret_cast<const float*>(WM + u), nr, ni);
        cv::v_load_deinterleave(reinterpret_cast<const float*>(U + u), ur, ui);
        cv::v_load_deinterleave(reinterpret_cast<const float*>(Zp + u), zr, zi);
        q = q * vS;
        pi = pi * vS;
        ni = ni * vS;
        ur = ur + vU * (p * (ar + mr) - q * (ai + mi));
        ui = ui + vU * (p * (ai - mi) + q * (ar - mr));
        zr = zr + (vP * (ar * pr - ai * pi) + vM * (mr * nr - mi * ni));
        zi = zi + (vP * (ar * pi + ai * pr) - vM * (mr * ni + mi * nr));
        cv::v_store_interleave(reinterpret_cast<float*>(U + u), ur, ui);
        cv::v_store_interleave(reinterpret_cast<float*>(Zp + u), zr, zi);
        cv::v_store_interleave(reinterpret_cast<float*>(MZ + u),
          vP * (mr * pr - mi * pi) + vM * (ar * nr - ai * ni),
          vP * (mr * pi + mi * pr) - vM * (ar * ni + ai * nr));
      }
#endif
      const float* A = reinterpret_cast<const float*>(F);
      const float* M = reinterpret_cast<const float*>(MF);
      const float* Wu2 = reinterpret_cast<const float*>(WU);
      const float* Wp2 = reinterpret_cast<const float*>(WP);
      const float* Wm2 = reinterpret_cast<const float*>(WM);
      float* U2 = reinterpret_cast<float*>(U);
      float* Z2 = reinterpret_cast<float*>(Zp);
      float* MZ2 = reinterpret_cast<float*>(MZ);
      for (; u < hw; ++u)
      {
        const float ar = A[2 * u], ai = A[2 * u + 1], mr = M[2 * u], mi = M[2 * u + 1];
        const float p = Wu2[2 * u], q = s * Wu2[2 * u + 1];
        // a + conj m = (ar + mr) + i (ai − mi); i q (a − conj m) = −q (ai + mi) + i q (ar − mr)
        U2[2 * u] += cU * (p * (ar + mr) - q * (ai + mi));
        U2[2 * u + 1] += cU * (p * (ai - mi) + q * (ar - mr));
        const float pr = Wp2[2 * u], pi = s * Wp2[2 * u + 1], nr = Wm2[2 * u],
                    ni = s * Wm2[2 * u + 1];
        // Z(ω) += cZp a Wp + cZm conj(m Wm);   Z(−ω) = cZp m Wp + cZm conj(a Wm)
        Z2[2 * u] += cZp * (ar * pr - ai * pi) + cZm * (mr * nr - mi * ni);
        Z2[2 * u + 1] += cZp * (ar * pi + ai * pr) - cZm * (mr * ni + mi * nr);
        MZ2[2 * u] = cZp * (mr * pr - mi * pi) + cZm * (ar * nr - ai * ni);
        MZ2[2 * u + 1] = cZp * (mr * pi + mi * pr) - cZm * (ar * ni + ai * nr);
      }
    }
    // Z(−ω) for the columns whose mirror is not in the half-plane: 1 .. (fw+1)/2 − 1 (column 0
    // and, for an even fw, column fw/2 are their own mirror's column and were done as ω).
    for (int u = 1; u < (fw + 1) / 2; ++u)
    {
      Zm[fw - u] += MZ[u];
    }
  }
}

// The votes of the tokens `near` (those within R of `out`) on the tile `out` of `region`, into
// `maps`, with the tile buffers `b` (fh × fw spectra) and the kernel spectra `W`.
void VoteTile(const std::vector<SaliencyToken>& near, const PixelRegion& region,
  const PixelRegion& out, int n, const std::vector<cv::Mat>& W, const std::vector<double>& c,
  float kappa, TileBuffers& b, const SaliencyMaps& maps)
{
  const int fh = b.Z.rows, fw = b.Z.cols, hw = HalfWidth(fw);
  // f_0 is real: it lives in U0's memory (fh × (fw/2+1) complex ≥ fh × fw floats) until its
  // spectrum is taken (U0 is written after).
  cv::Mat real0(fh, fw, CV_32F, b.U0.data);
  const auto row = [&](const SaliencyToken& t) { return (t.Y - out.Y0 + fh) % fh; };
  const auto col = [&](const SaliencyToken& t) { return (t.X - out.X0 + fw) % fw; };

  // k = 0: f_0 = s + b (real input, so a real-to-complex transform)
  real0.setTo(0);
  for (const SaliencyToken& t : near)
  {
    real0.at<float>(row(t), col(t)) = t.Stick + t.Ball;
  }
  cv::Mat F0 = b.Tokens.colRange(0, hw);
  ForwardReal(real0, F0);
  FirstHarmonic(F0, W[0], W[1], static_cast<float>(c[0]), static_cast<float>(c[1]), b.U0, b.Z);
  // k = 1 .. n+1: f_k = s e^{-2ikβ}; f_{-k} = conj(f_k), so F_{-k}(ω) = conj(F_k(−ω)).
  for (int k = 1; k <= n + 1; ++k)
  {
    b.Tokens.setTo(cv::Scalar::all(0));
    for (const SaliencyToken& t : near)
    {
      // e^{-2ikβ} = conj(e^{2iβ})^k
      const cfloat e = std::pow(cfloat(t.Cos2Beta, -t.Sin2Beta), k);
      b.Tokens.at<cfloat>(row(t), col(t)) = t.Stick * e;
    }
    ForwardComplex(b.Tokens);
    // U0 takes m = ±k (W_{2k}), Z takes m = k − 1 (W_{2k+2}) and m = −k − 1 (W_{2−2k} =
    // conj W_{2k−2}); the coefficients vanish beyond |m| = n (the kernels passed then are
    // placeholders multiplied by 0).
    const float cU = k <= n ? static_cast<float>(c[k]) : 0.f;
    const float cZp = static_cast<float>(c[k - 1]);
    const float cZm = k <= n - 1 ? static_cast<float>(c[k + 1]) : 0.f;
    const cv::Mat& Wp = W[k + 1];
    AccumulateHarmonic(
      b.Tokens, k <= n ? W[k] : Wp, Wp, k <= n - 1 ? W[k - 1] : Wp, cU, cZp, cZm, b);
  }
  // Inverse transforms: only the first out.Height rows (the tile's pixels) are needed.
  // u0 is real (its spectrum is Hermitian): a complex-to-real inverse, half the work.
  cv::Mat u0(fh, fw, CV_32F, b.Tokens.data); // F_k is no longer needed
  InverseReal(b.U0, u0, out.Height);
  InverseComplex(b.Z, out.Height);
  // Self votes are not in the kernels (w_j(0) = 0): add the tokens' own tensors.
  for (const SaliencyToken& t : near)
  {
    if (t.X >= out.X0 && t.X < out.X0 + out.Width && t.Y >= out.Y0 && t.Y < out.Y0 + out.Height)
    {
      u0.at<float>(t.Y - out.Y0, t.X - out.X0) += kappa * (t.Stick + t.Ball);
      b.Z.at<cfloat>(t.Y - out.Y0, t.X - out.X0) +=
        kappa * t.Stick * cfloat(t.Cos2Beta, t.Sin2Beta);
    }
  }
  for (int y = 0; y < out.Height; ++y)
  {
    const float* U0 = u0.ptr<float>(y);
    const cfloat* Z = b.Z.ptr<cfloat>(y);
    const std::size_t at =
      std::size_t(out.Y0 - region.Y0 + y) * region.Width + (out.X0 - region.X0);
    const float* z = reinterpret_cast<const float*>(Z); // std::complex is {re, im}
    EigenRow(U0, z, z + 1, 2, out.Width, maps, at);
  }
}
