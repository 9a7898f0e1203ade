#pragma once
// FFTW's planner is not thread safe: every plan is made (and destroyed) under this lock.
#include <mutex>

namespace sfrc::fft::detail {
std::mutex& fftw_planner_mutex();
}
