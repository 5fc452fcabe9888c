// Test access to a Renderer's device (a friend of Renderer), for calls no product code makes.
#pragma once

#include "render/renderer.hpp"

namespace render {

struct RendererTestHooks {
  // Makes one deliberate invalid Vulkan call (a sampler with anisotropy while the feature is
  // off), so tests can prove that the validation layer is active and its messages are counted.
  static void provoke_validation_message(Renderer& renderer);
};

}  // namespace render
