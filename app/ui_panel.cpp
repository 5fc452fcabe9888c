#include "ui_panel.hpp"

#include "initial_view.hpp"
#include "light_controls.hpp"

#include "render/baked_lightfield.hpp"

#include <imgui.h>

#include <algorithm>

namespace viewer {
namespace {

std::size_t triangle_count(const render::Model& m) {
  std::size_t n = 0;
  for (const auto& inst : m.instances)
    for (const auto& p : m.meshes[std::size_t(inst.mesh)].primitives) n += p.triangle_count();
  return n;
}

}  // namespace

void draw_panel(PanelState& s) {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(420, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("shadebake");
  ImGui::Text("%s (%s), %dx MSAA", s.renderer.device_name().c_str(), s.renderer.device_type().c_str(),
              s.renderer.samples());
  ImGui::Text("frame time %.2f ms (%.0f fps), %ld frames", s.frame_ms, s.frame_ms > 0 ? 1000.0 / s.frame_ms : 0.0,
              s.presented);

  ImGui::Separator();
  ImGui::TextUnformatted("display");
  for (render::DisplayMode m : {render::DisplayMode::Texture, render::DisplayMode::Gltf, render::DisplayMode::Svbrdf,
                                render::DisplayMode::Lightfield}) {
    const bool all = std::all_of(s.view.modes.begin(), s.view.modes.end(), [&](auto x) { return x == m; });
    if (ImGui::RadioButton(render::display_mode_name(m), all))
      s.view.modes = modes_for(s.renderer, s.scene.objects.size(), m);
    ImGui::SameLine();
  }
  ImGui::TextDisabled("(M, 1, 2, 3, 4)");
  ImGui::Checkbox("error heat map (E)", &s.view.error_overlay);
  if (s.view.error_overlay) {
    ImGui::DragFloatRange2("log2 range", &s.view.error_range_log2.x, &s.view.error_range_log2.y, 0.1f, -40.0f, 10.0f,
                           "2^%.1f", "2^%.1f");
    ImGui::TextDisabled("bound width 2^%.1f (dark) .. 2^%.1f (bright)", double(s.view.error_range_log2.x),
                        double(s.view.error_range_log2.y));
  }
  if (ImGui::Button("screenshot (F12)")) s.screenshot_requested = true;
  if (!s.last_screenshot.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", s.last_screenshot.c_str());
  }
  if (ImGui::TreeNodeEx("lights (svbrdf mode)", ImGuiTreeNodeFlags_DefaultOpen)) {
    int distant = 0;
    for (std::size_t k = 0; k < s.view.lights.size(); ++k) {
      render::SceneLight& l = s.view.lights[k];
      ImGui::PushID(int(k));
      if (l.type == render::SceneLight::Type::Distant) {
        glm::dvec2 a = light_angles(l);
        float az = float(a.x), el = float(a.y);
        ImGui::Text("distant %d", ++distant);
        bool changed = ImGui::SliderFloat("azimuth", &az, -180.0f, 180.0f, "%.0f deg");
        changed |= ImGui::SliderFloat("elevation", &el, -89.0f, 89.0f, "%.0f deg");
        if (changed) set_light_angles(l, az, el);
        ImGui::SliderFloat("intensity", &l.intensity, 0.0f, 4.0f);
      } else if (l.type == render::SceneLight::Type::Ambient) {
        ImGui::SliderFloat("ambient", &l.intensity, 0.0f, 2.0f);
      } else {
        ImGui::Text("point light at %.2f, %.2f, %.2f", l.position.x, l.position.y, l.position.z);
        ImGui::SliderFloat("intensity", &l.intensity, 0.0f, 100.0f);
      }
      ImGui::PopID();
    }
    if (ImGui::Button("add a distant light")) s.view.lights.push_back(distant_light(30.0, 45.0, 1.0));
    ImGui::TextDisabled("arrows or Alt+drag: move the first distant light");
    ImGui::TreePop();
  }
  const auto& cam = s.view.camera;
  ImGui::Text("camera %.1f, %.1f, %.3f", cam.azimuth_deg, cam.elevation_deg, cam.distance);
  ImGui::TextDisabled("drag: rotate, shift+drag: pan, wheel: zoom, R: reset");

  ImGui::Separator();
  ImGui::TextUnformatted("objects");
  for (std::size_t i = 0; i < s.scene.objects.size(); ++i) {
    const render::SceneObject& o = s.scene.objects[i];
    ImGui::PushID(int(i));
    if (ImGui::CollapsingHeader(o.name.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::Text("shown as %s, %zu triangles", render::display_mode_name(s.renderer.shown_mode(i, s.view)),
                  triangle_count(o.model));
      if (!o.material.empty()) ImGui::Text("material %s, shader %s", o.material.c_str(), o.shader.c_str());
      if (o.lightfield) {
        const auto& g = o.lightfield->file.header.grid;
        ImGui::Text("light field: %zu slabs, camera %dx%d, image %dx%d", o.lightfield->file.header.slabs.size(), g.ns,
                    g.nt, g.nu, g.nv);
        if (!o.lightfield->stats.empty() && ImGui::TreeNodeEx("light-field statistics (stats.json)", 0)) {
          if (ImGui::BeginTable("lfstats", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed);
            ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
            for (const auto& [key, value] : o.lightfield->stats) {
              ImGui::TableNextRow();
              ImGui::TableNextColumn();
              ImGui::TextUnformatted(key.c_str());
              ImGui::TableNextColumn();
              ImGui::TextWrapped("%s", value.c_str());
            }
            ImGui::EndTable();
          }
          ImGui::TreePop();
        }
      }
      if (o.texture) {
        ImGui::Text("texture %dx%d, max error %.3e", o.texture->value.width, o.texture->value.height,
                    double(o.texture->max_error));
        if (!o.texture->stats.empty() &&
            ImGui::TreeNodeEx("bake statistics (stats.json)", i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
          if (ImGui::BeginTable("stats", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed);
            ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
            for (const auto& [key, value] : o.texture->stats) {
              ImGui::TableNextRow();
              ImGui::TableNextColumn();
              ImGui::TextUnformatted(key.c_str());
              ImGui::TableNextColumn();
              ImGui::TextWrapped("%s", value.c_str());
            }
            ImGui::EndTable();
          }
          ImGui::TreePop();
        }
      }
      if (o.svbrdf) {
        ImGui::Text("svbrdf maps %dx%d, largest fit error %.3f", o.svbrdf->diffuse.width, o.svbrdf->diffuse.height,
                    double(o.svbrdf->max_error));
        if (!o.svbrdf->stats.empty() && ImGui::TreeNode("svbrdf statistics (stats.json)")) {
          if (ImGui::BeginTable("svbrdf_stats", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed);
            ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
            for (const auto& [key, value] : o.svbrdf->stats) {
              ImGui::TableNextRow();
              ImGui::TableNextColumn();
              ImGui::TextUnformatted(key.c_str());
              ImGui::TableNextColumn();
              ImGui::TextWrapped("%s", value.c_str());
            }
            ImGui::EndTable();
          }
          ImGui::TreePop();
        }
      }
    }
    ImGui::PopID();
  }
  ImGui::End();
}

}  // namespace viewer
