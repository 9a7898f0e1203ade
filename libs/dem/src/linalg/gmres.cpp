#include "sfrc/dem/linalg/gmres.hpp"

#include <cmath>

namespace sfrc::dem {

namespace {

double dot(const double* a, const double* b, std::size_t n) {
  double s = 0;
  for (std::size_t k = 0; k < n; ++k) s += a[k] * b[k];
  return s;
}

}  // namespace

GmresReport gmres(const std::function<void(const double*, double*)>& product,
                  const std::function<void(const double*, double*)>& preconditioner, std::size_t size, const double* b,
                  double* x, const GmresSettings& settings) {
  GmresReport report;
  const std::size_t m = static_cast<std::size_t>(settings.restart);
  const double b_norm = std::sqrt(dot(b, b, size));
  std::vector<double> r(size), z(size), w(size);
  auto true_residual = [&] {
    product(x, w.data());
    for (std::size_t k = 0; k < size; ++k) r[k] = b[k] - w[k];
    return std::sqrt(dot(r.data(), r.data(), size));
  };
  if (b_norm == 0) {
    for (std::size_t k = 0; k < size; ++k) x[k] = 0;
    report.converged = true;
    return report;
  }
  double beta = true_residual();
  report.residual = beta / b_norm;
  if (report.residual <= settings.tolerance) {
    report.converged = true;
    return report;
  }
  std::vector<double> basis((m + 1) * size);         // Arnoldi vectors v_0 .. v_m
  std::vector<double> hessenberg((m + 1) * m, 0.0);  // H(row, column) at [row * m + column]
  std::vector<double> cosines(m), sines(m), g(m + 1), y(m);
  while (report.iterations < settings.max_iterations) {
    for (std::size_t k = 0; k < size; ++k) basis[k] = r[k] / beta;
    std::fill(g.begin(), g.end(), 0.0);
    g[0] = beta;
    std::size_t used = 0;
    for (std::size_t j = 0; j < m && report.iterations < settings.max_iterations; ++j) {
      ++report.iterations;
      preconditioner(&basis[j * size], z.data());
      product(z.data(), w.data());
      for (std::size_t i = 0; i <= j; ++i) {
        const double* v = &basis[i * size];
        const double h = dot(w.data(), v, size);
        hessenberg[i * m + j] = h;
        for (std::size_t k = 0; k < size; ++k) w[k] -= h * v[k];
      }
      const double h_next = std::sqrt(dot(w.data(), w.data(), size));
      hessenberg[(j + 1) * m + j] = h_next;
      if (h_next > 0)
        for (std::size_t k = 0; k < size; ++k) basis[(j + 1) * size + k] = w[k] / h_next;
      // The earlier rotations on the new column, then the one that zeroes H(j + 1, j).
      for (std::size_t i = 0; i < j; ++i) {
        const double a = hessenberg[i * m + j], c = hessenberg[(i + 1) * m + j];
        hessenberg[i * m + j] = cosines[i] * a + sines[i] * c;
        hessenberg[(i + 1) * m + j] = -sines[i] * a + cosines[i] * c;
      }
      const double a = hessenberg[j * m + j], c = hessenberg[(j + 1) * m + j], rho = std::hypot(a, c);
      cosines[j] = rho > 0 ? a / rho : 1.0;
      sines[j] = rho > 0 ? c / rho : 0.0;
      hessenberg[j * m + j] = rho;
      hessenberg[(j + 1) * m + j] = 0.0;
      g[j + 1] = -sines[j] * g[j];
      g[j] = cosines[j] * g[j];
      used = j + 1;
      if (std::fabs(g[j + 1]) <= settings.tolerance * b_norm || h_next == 0) break;
    }
    // x += M^-1 V y, H y = g (upper triangular after the rotations).
    for (std::size_t i = used; i-- > 0;) {
      double s = g[i];
      for (std::size_t k = i + 1; k < used; ++k) s -= hessenberg[i * m + k] * y[k];
      y[i] = hessenberg[i * m + i] != 0 ? s / hessenberg[i * m + i] : 0.0;
    }
    std::fill(w.begin(), w.end(), 0.0);
    for (std::size_t i = 0; i < used; ++i)
      for (std::size_t k = 0; k < size; ++k) w[k] += y[i] * basis[i * size + k];
    preconditioner(w.data(), z.data());
    for (std::size_t k = 0; k < size; ++k) x[k] += z[k];
    beta = true_residual();
    report.residual = beta / b_norm;
    if (report.residual <= settings.tolerance) {
      report.converged = true;
      break;
    }
  }
  return report;
}

}  // namespace sfrc::dem
