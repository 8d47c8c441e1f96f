#include "ogrid_poisson.h"

#include "simd_dispatch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fftw3.h>
#include <mutex>
#include <new>
#include <numbers>

namespace wap {

namespace {
// FFTW's planner is not thread-safe (its plans are); studies may build solvers on several
// threads, so plan creation and destruction take this lock. It guards FFTW's own state only.
std::mutex& planner_lock() {
  static std::mutex m;
  return m;
}
} // namespace

OGridPoisson::OGridPoisson(const OGrid& grid)
    : g_(grid), n_(grid.n()), m_(grid.m()), nk_(grid.n() / 2 + 1) {
  const int lines = m_ + 1;
  real_ = fftw_alloc_real(static_cast<std::size_t>(n_) * lines);
  spec_ = reinterpret_cast<std::complex<double>*>(
      fftw_alloc_complex(static_cast<std::size_t>(nk_) * lines));
  if (!real_ || !spec_)
    throw std::bad_alloc();
  {
    std::lock_guard<std::mutex> lock(planner_lock());
    int len[] = {n_};
    forward_ = fftw_plan_many_dft_r2c(1, len, lines, real_, nullptr, 1, n_,
                                      reinterpret_cast<fftw_complex*>(spec_), nullptr, 1, nk_,
                                      FFTW_ESTIMATE);
    backward_ = fftw_plan_many_dft_c2r(1, len, lines, reinterpret_cast<fftw_complex*>(spec_),
                                       nullptr, 1, nk_, real_, nullptr, 1, n_, FFTW_ESTIMATE);
  }
  // Mode k of the eta second difference: -(2 - 2 cos(2 pi k / N)) / d_eta^2.
  cprime_.assign(static_cast<std::size_t>(nk_) * lines, 0.0);
  inv_denom_.assign(static_cast<std::size_t>(nk_) * lines, 0.0);
  const double de2 = grid.d_eta() * grid.d_eta();
  for (int k = 0; k < nk_; ++k) {
    const double lam = (2.0 - 2.0 * std::cos(2.0 * std::numbers::pi * k / n_)) / de2;
    double cp = 0.0; // c' of the previous line (the wall line is known)
    for (int j = 1; j < m_; ++j) {
      const double a = grid.lower(j), b = grid.diag(j) - lam, c = grid.upper(j);
      const double denom = b - a * cp;
      const std::size_t q = k + static_cast<std::size_t>(nk_) * j;
      inv_denom_[q] = 1.0 / denom;
      cp = c / denom;
      cprime_[q] = cp;
    }
  }
}

OGridPoisson::~OGridPoisson() {
  std::lock_guard<std::mutex> lock(planner_lock());
  fftw_destroy_plan(static_cast<fftw_plan>(forward_));
  fftw_destroy_plan(static_cast<fftw_plan>(backward_));
  for (auto* list : {&forward_rows_, &backward_rows_})
    for (auto& [rows, p] : *list)
      fftw_destroy_plan(static_cast<fftw_plan>(p));
  fftw_free(real_);
  fftw_free(spec_);
}

void* OGridPoisson::plan(bool forward, int rows) {
  if (rows == m_ + 1)
    return forward ? forward_ : backward_;
  auto& list = forward ? forward_rows_ : backward_rows_;
  for (const auto& [r, p] : list)
    if (r == rows)
      return p;
  std::lock_guard<std::mutex> lock(planner_lock());
  int len[] = {n_};
  void* p =
      forward ? static_cast<void*>(fftw_plan_many_dft_r2c(1, len, rows, real_, nullptr, 1, n_,
                                                          reinterpret_cast<fftw_complex*>(spec_),
                                                          nullptr, 1, nk_, FFTW_ESTIMATE))
              : static_cast<void*>(
                    fftw_plan_many_dft_c2r(1, len, rows, reinterpret_cast<fftw_complex*>(spec_),
                                           nullptr, 1, nk_, real_, nullptr, 1, n_, FFTW_ESTIMATE));
  list.emplace_back(rows, p);
  return p;
}

void OGridPoisson::solve(std::vector<double>& psi) {
  const std::size_t total = static_cast<std::size_t>(n_) * (m_ + 1);
  std::memcpy(real_, psi.data(), total * sizeof(double));
  fftw_execute(static_cast<fftw_plan>(forward_));
  sweep();
  fftw_execute(static_cast<fftw_plan>(backward_));
  const double scale = 1.0 / n_;
  for (int j = 1; j < m_; ++j) {
    const std::size_t o = static_cast<std::size_t>(n_) * j;
    for (int i = 0; i < n_; ++i)
      psi[o + i] = real_[o + i] * scale;
  }
}

void OGridPoisson::solve_spectrum(const double* in, int rows, Spectrum& out) {
  rows = std::clamp(rows, 1, m_ + 1);
  std::memcpy(real_, in, static_cast<std::size_t>(n_) * rows * sizeof(double));
  fftw_execute(static_cast<fftw_plan>(plan(true, rows)));
  std::fill(spec_ + static_cast<std::size_t>(nk_) * rows,
            spec_ + static_cast<std::size_t>(nk_) * (m_ + 1), std::complex<double>(0.0, 0.0));
  sweep();
  out.assign(spec_, spec_ + static_cast<std::size_t>(nk_) * (m_ + 1));
}

WAP_SIMD_CLONES void OGridPoisson::field_rows(const Spectrum& spectrum, int row0, int count,
                                              double* out) {
  std::copy(spectrum.begin() + static_cast<std::ptrdiff_t>(nk_) * row0,
            spectrum.begin() + static_cast<std::ptrdiff_t>(nk_) * (row0 + count), spec_);
  fftw_execute(static_cast<fftw_plan>(plan(false, count)));
  const double scale = 1.0 / n_;
  const std::size_t total = static_cast<std::size_t>(n_) * count;
  for (std::size_t q = 0; q < total; ++q)
    out[q] = real_[q] * scale;
}

OGridPoisson::LocalTail OGridPoisson::local_tail(int rows) const {
  // With a zero right-hand side beyond row R-1 the forward sweep gives d_j = d_{R-1} P_j,
  // P_j = P_{j-1} (-a_j / denom_j), and the back substitution x_j = d_{R-1} Q_j with
  // Q_{M-1} = P_{M-1}, Q_j = P_j - c'_j Q_{j+1} (the far-field row is zero).
  LocalTail t;
  t.rows = std::clamp(rows, 2, m_);
  t.profile.assign(static_cast<std::size_t>(nk_) * (m_ + 1), 0.0);
  const int r1 = t.rows - 1;
  for (int k = 0; k < nk_; ++k) {
    double P = 1.0;
    t.profile[k + static_cast<std::size_t>(nk_) * r1] = P;
    for (int j = r1 + 1; j < m_; ++j) {
      P *= -g_.lower(j) * inv_denom_[k + static_cast<std::size_t>(nk_) * j];
      t.profile[k + static_cast<std::size_t>(nk_) * j] = P;
    }
    for (int j = m_ - 2; j >= r1; --j) {
      const std::size_t q = k + static_cast<std::size_t>(nk_) * j;
      t.profile[q] -= cprime_[q] * t.profile[q + nk_];
    }
  }
  return t;
}

WAP_SIMD_CLONES void OGridPoisson::add_local_solution(const double* in, const LocalTail& tail,
                                                      Spectrum& total) {
  const int rows = tail.rows, r1 = rows - 1;
  std::memcpy(real_, in, static_cast<std::size_t>(n_) * rows * sizeof(double));
  fftw_execute(static_cast<fftw_plan>(plan(true, rows)));
  std::complex<double>* s = spec_;
  // forward sweep on rows 1 .. R-1 (the far field's term is zero)
  for (int j = 1; j <= r1; ++j) {
    const double a = g_.lower(j);
    std::complex<double>* row = s + static_cast<std::size_t>(nk_) * j;
    const std::complex<double>* prev = row - nk_;
    const double* inv = inv_denom_.data() + static_cast<std::size_t>(nk_) * j;
    for (int k = 0; k < nk_; ++k)
      row[k] = (row[k] - a * prev[k]) * inv[k];
  }
  // rows R-1 .. M-1: d_{R-1} times the tail; then back substitution on rows R-2 .. 1
  const std::complex<double>* d = s + static_cast<std::size_t>(nk_) * r1;
  for (int j = m_ - 1; j >= r1; --j) {
    std::complex<double>* out = total.data() + static_cast<std::size_t>(nk_) * j;
    const double* q = tail.profile.data() + static_cast<std::size_t>(nk_) * j;
    for (int k = 0; k < nk_; ++k)
      out[k] += d[k] * q[k];
  }
  {
    std::complex<double>* row = s + static_cast<std::size_t>(nk_) * r1;
    const double* q = tail.profile.data() + static_cast<std::size_t>(nk_) * r1;
    for (int k = 0; k < nk_; ++k)
      row[k] *= q[k];
  }
  for (int j = r1 - 1; j >= 1; --j) {
    std::complex<double>* row = s + static_cast<std::size_t>(nk_) * j;
    const std::complex<double>* next = row + nk_;
    const double* cp = cprime_.data() + static_cast<std::size_t>(nk_) * j;
    for (int k = 0; k < nk_; ++k)
      row[k] -= cp[k] * next[k];
  }
  for (int j = 0; j < r1; ++j) {
    std::complex<double>* out = total.data() + static_cast<std::size_t>(nk_) * j;
    const std::complex<double>* row = s + static_cast<std::size_t>(nk_) * j;
    for (int k = 0; k < nk_; ++k)
      out[k] += row[k];
  }
}

WAP_SIMD_CLONES void OGridPoisson::sweep() {
  // Forward sweep: d_j = (r_j - a_j d_{j-1}) / denom_j with d_0 = psi_0 (the wall's value
  // moves to the right-hand side of line 1, the far field's to that of line M-1).
  std::complex<double>* s = spec_;
  for (int j = 1; j < m_; ++j) {
    const double a = g_.lower(j);
    std::complex<double>* row = s + static_cast<std::size_t>(nk_) * j;
    const std::complex<double>* prev = s + static_cast<std::size_t>(nk_) * (j - 1);
    const double* inv = inv_denom_.data() + static_cast<std::size_t>(nk_) * j;
    if (j == m_ - 1) {
      const double c = g_.upper(j);
      const std::complex<double>* far = s + static_cast<std::size_t>(nk_) * m_;
      for (int k = 0; k < nk_; ++k)
        row[k] = (row[k] - a * prev[k] - c * far[k]) * inv[k];
    } else {
      for (int k = 0; k < nk_; ++k)
        row[k] = (row[k] - a * prev[k]) * inv[k];
    }
  }
  // Back substitution; rows 0 and M keep the boundary values.
  for (int j = m_ - 2; j >= 1; --j) {
    std::complex<double>* row = s + static_cast<std::size_t>(nk_) * j;
    const std::complex<double>* next = s + static_cast<std::size_t>(nk_) * (j + 1);
    const double* cp = cprime_.data() + static_cast<std::size_t>(nk_) * j;
    for (int k = 0; k < nk_; ++k)
      row[k] -= cp[k] * next[k];
  }
}

} // namespace wap
