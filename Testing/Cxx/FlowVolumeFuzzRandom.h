// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFuzzRandom.h
 * @brief The fuzz harnesses' random numbers (one generator per case, with the
 * description of what was drawn) and the random smooth vector field.
 */
#ifndef FlowVolumeFuzzRandom_h
#define FlowVolumeFuzzRandom_h

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

namespace fvfuzz
{

/// Random numbers of one case, with the description of what was drawn.
struct Rng
{
  explicit Rng(std::uint64_t seed)
    : Engine(seed * 0x9E3779B97F4A7C15ULL + 12345)
  {
  }
  std::mt19937_64 Engine;
  std::string Desc;

  double U(double a = 0.0, double b = 1.0)
  {
    return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(this->Engine);
  }
  int I(int n) { return n <= 0 ? 0 : static_cast<int>(this->Engine() % static_cast<unsigned>(n)); }
  int Range(int lo, int hi) { return lo + this->I(hi - lo + 1); }
  bool P(double p) { return this->U() < p; }
  double LogU(double lo, double hi)
  {
    return std::pow(10.0, this->U(std::log10(lo), std::log10(hi)));
  }
  /// A value that breaks arithmetic: NaN, +-Inf, +-1e300, denormal, 0, -0, 1e154, 1e-162.
  double Special()
  {
    static const double v[] = { std::numeric_limits<double>::quiet_NaN(), HUGE_VAL, -HUGE_VAL,
      1e300, -1e300, 4e-320, 0.0, -0.0, 1.5e154, 1e-162, std::numeric_limits<double>::max() };
    return v[this->I(sizeof(v) / sizeof(v[0]))];
  }
  void Say(const std::string& s)
  {
    if (!this->Desc.empty())
    {
      this->Desc += ' ';
    }
    this->Desc += s;
  }
};

/// v with 3 significant digits (for the case descriptions).
inline std::string Num(double v)
{
  char b[32];
  std::snprintf(b, sizeof(b), "%.3g", v);
  return b;
}

/// A smooth random field v(x) = B + A (x - C) + Amp sin(K x), with special
/// values (NaN, Inf, huge, denormal) sprinkled or everywhere, or a scale.
struct FieldFunction
{
  double A[9], B[3], C[3] = { 0, 0, 0 }, K = 0.0, Amp = 0.0;
  double Scale = 1.0;
  double SpecialFraction = 0.0;
  bool AllSpecial = false;
  double SpecialValue = 0.0;

  void Draw(Rng& r)
  {
    const double s = r.P(0.1) ? r.LogU(1e-3, 1e3) : 1.0;
    for (double& a : this->A)
    {
      a = r.U(-1, 1) * s;
    }
    for (double& b : this->B)
    {
      b = r.U(-1, 1);
    }
    if (r.P(0.2))
    {
      this->B[0] = this->B[1] = this->B[2] = 0.0; // a stagnation point somewhere
    }
    this->K = r.U(0, 6);
    this->Amp = r.P(0.5) ? r.U(0, 0.5) : 0.0;
    std::string d = "v=lin";
    const int mode = r.I(20);
    if (mode == 0)
    {
      this->Scale = r.Special();
      d += "*" + Num(this->Scale);
    }
    else if (mode == 1)
    {
      this->Scale = r.P(0.5) ? r.LogU(1e150, 1e300) : r.LogU(1e-320, 1e-150);
      d += "*" + Num(this->Scale);
    }
    else if (mode == 2)
    {
      this->AllSpecial = true;
      this->SpecialValue = r.Special();
      d += " all=" + Num(this->SpecialValue);
    }
    else if (mode < 6)
    {
      this->SpecialFraction = r.U(0.0, 0.3);
      this->SpecialValue = r.Special();
      d += " " + Num(this->SpecialFraction) + "x" + Num(this->SpecialValue);
    }
    else if (mode == 6)
    {
      for (double& a : this->A)
      {
        a = 0.0; // uniform
      }
      this->Amp = 0.0;
      d += " uniform";
    }
    r.Say(d);
  }

  void operator()(Rng& r, const double x[3], double v[3]) const
  {
    for (int i = 0; i < 3; ++i)
    {
      v[i] = this->B[i] + this->Amp * std::sin(this->K * x[(i + 1) % 3]);
      for (int k = 0; k < 3; ++k)
      {
        v[i] += this->A[3 * i + k] * (x[k] - this->C[k]);
      }
      v[i] *= this->Scale;
    }
    if (this->AllSpecial || (this->SpecialFraction > 0.0 && r.P(this->SpecialFraction)))
    {
      v[r.I(3)] = this->SpecialValue;
    }
  }
};

} // namespace fvfuzz

#endif
