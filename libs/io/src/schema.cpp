#include "sfrc/io/schema.hpp"

#include <cstdlib>
#include <ctime>

#include "sfrc/core/error.hpp"
#include "sfrc/core/version.hpp"

namespace sfrc::io {
namespace {
// The creation time, or SOURCE_DATE_EPOCH when set (reproducible files: same inputs, same bytes).
std::string utc_now() {
  std::time_t t = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) t = static_cast<std::time_t>(std::atoll(epoch));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

File open_checked(const std::string& path) {
  File f = File::open_read(path);
  if (!f.has_attribute("schema"))
    throw Error(ErrorContext{path, "@schema", "", "an sfrc file (root attribute schema = sfrc/N)"},
                "not an sfrc file");
  const std::string schema = f.attribute_string("schema");
  const auto slash = schema.find('/');
  const std::string name = schema.substr(0, slash);
  const int version = slash == std::string::npos ? -1 : std::atoi(schema.c_str() + slash + 1);
  if (name != kSchemaName || version < 1)
    throw Error(ErrorContext{path, "@schema", schema, std::string(kSchemaName) + "/1"}, "not an sfrc file");
  if (version > kSchemaVersion)
    throw Error(ErrorContext{path, "@schema", schema, std::string(kSchemaName) + "/" + std::to_string(kSchemaVersion)},
                "written by a newer sfrc; this build reads schema version " + std::to_string(kSchemaVersion));
  return f;
}
}  // namespace

void write_header(File& file, const std::string& kind, const Provenance& p) {
  file.set_attribute("schema", std::string(kSchemaName) + "/" + std::to_string(kSchemaVersion));
  file.set_attribute("kind", kind);
  file.set_attribute("creator", creator(p.tool));
  file.set_attribute("created", utc_now());
  file.set_attribute("command_line", p.command_line);
  file.set_attribute("step_key", p.step_key.empty() ? current_step_key() : p.step_key);
  file.create_group("provenance").write_string("config", p.config_yaml);
}

File open_kind(const std::string& path, const std::string& kind) {
  File f = open_checked(path);
  const std::string actual = f.has_attribute("kind") ? f.attribute_string("kind") : "";
  if (actual != kind)
    throw Error(ErrorContext{path, "@kind", actual, kind},
                std::string("wrong kind of file: this input must be ") + (kind.find_first_of("aeiou") == 0 ? "an" : "a") +
                    " '" + kind + "' file");
  return f;
}

std::string file_kind(const std::string& path) {
  File f = open_checked(path);
  return f.has_attribute("kind") ? f.attribute_string("kind") : "";
}

std::string current_step_key() {
  const char* k = std::getenv("SFRC_STEP_KEY");
  return k ? k : "";
}

}  // namespace sfrc::io
