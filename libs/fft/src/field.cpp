#include "sfrc/fft/field.hpp"

#include <fftw3.h>

#include <algorithm>
#include <new>

namespace sfrc::fft {

TensorField::TensorField(const GridShape& shape) : shape_(shape) {
  const std::size_t count = kComponents * shape.component_stride();
  data_ = static_cast<double*>(fftw_malloc(sizeof(double) * count));
  if (!data_) throw std::bad_alloc();
  std::fill(data_, data_ + count, 0.0);  // also the gaps between components
}

TensorField::~TensorField() {
  if (data_) fftw_free(data_);
}

TensorField::TensorField(TensorField&& o) noexcept : shape_(o.shape_), data_(o.data_) { o.data_ = nullptr; }

TensorField& TensorField::operator=(TensorField&& o) noexcept {
  if (this != &o) {
    if (data_) fftw_free(data_);
    shape_ = o.shape_;
    data_ = o.data_;
    o.data_ = nullptr;
  }
  return *this;
}

void TensorField::fill(const std::array<double, 6>& value) {
  for (int c = 0; c < kComponents; ++c) {
    double* p = component(c);
    const std::size_t rows = shape_.n[1] * shape_.local_nz(), px = shape_.padded_x();
#pragma omp parallel for schedule(static)
    for (std::size_t r = 0; r < rows; ++r) {
      std::fill(p + r * px, p + r * px + shape_.n[0], value[c]);
      std::fill(p + r * px + shape_.n[0], p + (r + 1) * px, 0.0);
    }
  }
}

}  // namespace sfrc::fft
