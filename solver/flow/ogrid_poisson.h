#pragma once
// A direct solve of psi_xixi + psi_etaeta = r on the O-grid (the streamfunction equation times
// h^2): a real FFT along eta on every line, one tridiagonal system across (in xi) per Fourier
// mode, factorised once, and the inverse FFT. Dirichlet values on the wall line (j = 0) and
// the far-field line (j = M). Exact to round-off for the discrete operator (second-order
// differences in both directions); cost O(N M log N). FFTW plans are made with FFTW_ESTIMATE,
// so a run is bit-reproducible.
#include "ogrid.h"

#include <complex>
#include <memory>
#include <vector>

namespace wap {

class OGridPoisson {
public:
  explicit OGridPoisson(const OGrid& grid);
  ~OGridPoisson();
  OGridPoisson(const OGridPoisson&) = delete;
  OGridPoisson& operator=(const OGridPoisson&) = delete;

  // psi: on entry rows 0 and M hold the boundary values, rows 1..M-1 the right-hand side r;
  // on exit the solution (rows 0 and M unchanged).
  void solve(std::vector<double>& psi);

  // The same solve in two halves, for solutions built from parts by linearity (the wall
  // solve of ogrid_flow): the spectrum of the solution whose boundary values and right-hand
  // side are rows 0 .. rows-1 of `in` (the rest zero), and rows [row0, row0 + count) of the
  // field of a spectrum. A spectrum is (M + 1) x (N/2 + 1) complex, row-major.
  using Spectrum = std::vector<std::complex<double>>;
  void solve_spectrum(const double* in, int rows, Spectrum& out);
  void field_rows(const Spectrum& spectrum, int row0, int count, double* out);

  // A right-hand side that lives near the wall only (rows 0 .. rows-1; zero beyond and on the
  // far field): per Fourier mode its solution on rows >= rows-1 is the value there times a
  // fixed profile (the tridiagonal solve's homogeneous tail), made once per `rows`. Then
  // add_local_solution costs O(rows) per mode plus the addition, not a sweep across.
  struct LocalTail {
    int rows = 0;
    std::vector<double> profile; // (M + 1) x (N/2 + 1): rows rows-1 .. M-1 used
  };
  LocalTail local_tail(int rows) const;
  // total += the spectrum of the solution whose boundary values and right-hand side are rows
  // 0 .. tail.rows-1 of `in`: the same as solve_spectrum(in, tail.rows, s); total += s, to
  // round-off.
  void add_local_solution(const double* in, const LocalTail& tail, Spectrum& total);

private:
  void sweep();                       // the tridiagonal solves across, on spec_
  void* plan(bool forward, int rows); // FFTW plan over the first `rows` rows, made once
  const OGrid& g_;
  int n_, m_, nk_;
  std::vector<double> cprime_, inv_denom_; // Thomas factors per (mode, line), mode fastest
  double* real_ = nullptr;                 // fftw buffers, (M+1) x N and (M+1) x (N/2+1)
  std::complex<double>* spec_ = nullptr;
  void* forward_ = nullptr;
  void* backward_ = nullptr;
  std::vector<std::pair<int, void*>> forward_rows_, backward_rows_; // partial-row plans
};

} // namespace wap
