#pragma once
// The sfrc file schema (docs/file-formats.md): root attributes on write,
// kind and version checks on read.
#include <string>

#include "sfrc/io/h5.hpp"

namespace sfrc::io {

inline constexpr const char* kSchemaName = "sfrc";
inline constexpr int kSchemaVersion = 1;

// Kinds of files: fibres, grid, effective, packing, model, calibration, run.
struct Provenance {
  std::string tool;          // "sfrc-meanfield"
  std::string command_line;  // the command that made the file
  std::string config_yaml;   // the resolved configuration
  std::string step_key;      // pipeline step hash ("" outside a pipeline)
};

// Root attributes schema ("sfrc/1"), kind, creator, created (UTC, ISO 8601), command_line,
// step_key, and /provenance/config.
void write_header(File& file, const std::string& kind, const Provenance& provenance);

// Opens an sfrc file and checks the schema name, version and kind, with a clear error
// naming the file otherwise.
File open_kind(const std::string& path, const std::string& kind);

// The kind of an sfrc file (checks the schema, not the kind).
std::string file_kind(const std::string& path);

// Environment variable SFRC_STEP_KEY (set by sfrc-run) or "".
std::string current_step_key();

}  // namespace sfrc::io
