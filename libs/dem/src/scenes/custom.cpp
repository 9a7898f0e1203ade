// The `custom` scene: only what the scene file states (groups, boundary, sensors); no section of
// its own, no analysis.
#include "sfrc/dem/scenes/scene.hpp"

namespace sfrc::dem {
namespace {

class CustomKind final : public SceneKind {
 public:
  void read(const Config&, const Scene&) override {}
  std::shared_ptr<SceneSetup> resolve(SceneResolution&) const override { return std::make_shared<SceneSetup>(); }
};

SFRC_REGISTER(SceneKindRegistry, "custom", []() -> std::unique_ptr<SceneKind> { return std::make_unique<CustomKind>(); });

}  // namespace
}  // namespace sfrc::dem
