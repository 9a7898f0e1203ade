// Fuzzer of the configuration readers: the input is a YAML document, read as every tool's
// configuration (sfrc-dem's scene with its solvers' sections, sfrc-calibrate, sfrc-fft,
// sfrc-fibres, sfrc-pack, sfrc-meanfield, an sfrc-run pipeline) and as a quantity with units.
// Bad input must end in sfrc::Error (the tools turn it into a message naming the field and a
// non-zero exit); anything else (another exception, a crash, a sanitizer report, a hang) is a
// finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "sfrc/calib/calibration.hpp"
#include "sfrc/core/config.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/units.hpp"
#include "sfrc/dem/scenes/scene.hpp"
#include "sfrc/dem/solvers/explicit.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"
#include "sfrc/dem/solvers/quasi_static.hpp"
#include "sfrc/fft/settings.hpp"
#include "sfrc/meanfield/settings.hpp"
#include "sfrc/micro/generator.hpp"
#include "sfrc/pack/packing.hpp"
#include "sfrc/pipeline/pipeline.hpp"

using namespace sfrc;

namespace {

template <class Read>
void expect_only_sfrc_errors(const std::string& text, Read read) {
  try {
    const Config c = Config::from_text(text, "fuzz.yaml");
    read(c);
    c.check_unknown_keys();
  } catch (const Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spdlog::set_level(spdlog::level::off);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse_quantity(text);
  } catch (const Error&) {
  }
  expect_only_sfrc_errors(text, [](const Config& c) {
    dem::read_scene(c);
    dem::read_linear_settings(c);
    dem::read_quasi_static_settings(c);
    dem::read_explicit_settings(c);
  });
  expect_only_sfrc_errors(text, [](const Config& c) { calib::read_calibration_settings(c); });
  expect_only_sfrc_errors(text, [](const Config& c) { fft::read_fft_settings(c); });
  expect_only_sfrc_errors(text, [](const Config& c) { micro::read_generator_settings(c); });
  expect_only_sfrc_errors(text, [](const Config& c) { pack::read_pack_settings(c); });
  expect_only_sfrc_errors(text, [](const Config& c) { meanfield::read_settings(c); });
  // A pipeline is read from its file (relative paths resolve against its folder).
  static const std::string pipeline = "fuzz_pipeline." + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(pipeline, std::ios::binary);
    out << text;
  }
  try {
    pipeline::load_plan(pipeline, {}, [](const std::string&) { return std::string("fuzz"); });
  } catch (const Error&) {
  }
  return 0;
}
