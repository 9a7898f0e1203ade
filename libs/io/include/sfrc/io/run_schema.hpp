#pragma once
// The parts of a `run` file that a scene writes and sfrc-post reads (docs/file-formats.md,
// "run"), declared once for the writer and the reader.
#include <array>

namespace sfrc::io::run_schema {

struct SeriesName {
  const char* name;
  const char* units;
};

// /series of a delamination run, beside its sensors' and /series/time (s): the reported
// displacement and force in the conventions of libs/post/delamination.hpp, the crack length from
// the load line, the energy dissipated, the external work, and the MMB's two loads and their
// displacements (force_1, force_2, opening, midspan_deflection; zero for DCB and ELS).
inline constexpr std::array<SeriesName, 9> kDelaminationSeries{{{"displacement", "m"},
                                                                 {"force", "N"},
                                                                 {"crack_length", "m"},
                                                                 {"dissipated", "J"},
                                                                 {"external_work", "J"},
                                                                 {"force_1", "N"},
                                                                 {"force_2", "N"},
                                                                 {"opening", "m"},
                                                                 {"midspan_deflection", "m"}}};

// /delamination: the specimen and the interface law, as attributes (SI units).
namespace delamination {
inline constexpr const char* group = "delamination";
inline constexpr const char* test = "test";  // DCB, ELS, MMB
inline constexpr const char* length = "length";
inline constexpr const char* width = "width";
inline constexpr const char* thickness = "thickness";        // both arms, 2h
inline constexpr const char* crack_length = "crack_length";  // a0
inline constexpr const char* E = "E";
inline constexpr const char* nu = "nu";
inline constexpr const char* G_Ic = "G_Ic";
inline constexpr const char* G_IIc = "G_IIc";
inline constexpr const char* power = "power";  // the power law's exponent (eq. 26)
inline constexpr const char* law = "law";      // power or benzeggagh-kenane
inline constexpr const char* eta_bk = "eta_bk";
inline constexpr const char* free_length = "free_length";      // ELS
inline constexpr const char* shear_modulus = "shear_modulus";  // ELS
inline constexpr const char* half_span = "half_span";          // MMB
inline constexpr const char* lever_arm = "lever_arm";          // MMB
inline constexpr const char* velocity_ratio = "velocity_ratio";  // MMB without its lever
}  // namespace delamination

}  // namespace sfrc::io::run_schema
