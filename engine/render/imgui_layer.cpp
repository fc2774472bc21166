#include "render/imgui_layer.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <filesystem>
#include <stdexcept>

#include "render/draw_list_snapshot.hpp"

namespace divesim::render {
namespace {

constexpr const char* kRegularFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kBoldFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

ImFont* add_font(ImGuiIO& io, const char* file, float px) {
  if (std::filesystem::exists(file)) {
    ImFontConfig config;
    config.OversampleH = 2;
    config.OversampleV = 2;
    // Latin-1 (degree sign), Greek (theta, delta) and general punctuation (en dash, bullet).
    static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2027, 0};
    if (ImFont* font = io.Fonts->AddFontFromFileTTF(file, px, &config, ranges)) {
      return font;
    }
  }
  ImFontConfig config;
  config.SizePixels = px;
  return io.Fonts->AddFontDefault(&config);
}

}  // namespace

ImGuiLayer::ImGuiLayer(float base_px) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // never write imgui.ini into the working directory
  io.LogFilename = nullptr;
  fonts_.regular = add_font(io, kRegularFont, base_px);
  fonts_.small = add_font(io, kRegularFont, 0.85F * base_px);
  fonts_.bold = add_font(io, kBoldFont, base_px);
  fonts_.large = add_font(io, kBoldFont, 1.3F * base_px);
  io.FontDefault = fonts_.regular;
  io.Fonts->Build();  // glyph metrics now: the HUD lays out its panels before the first frame begins
  ImGui::StyleColorsDark();
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext(context_);
    throw std::runtime_error("the ImGui OpenGL3 backend could not initialise");
  }
  if (previous != nullptr) ImGui::SetCurrentContext(previous);
}

ImGuiLayer::~ImGuiLayer() {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
}

void ImGuiLayer::begin_frame(int width, int height, float dt) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = dt > 0.0F ? dt : 1.0F / 30.0F;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

ImDrawList* ImGuiLayer::background() const {
  return ImGui::GetBackgroundDrawList();
}
ImDrawList* ImGuiLayer::foreground() const {
  return ImGui::GetForegroundDrawList();
}

void ImGuiLayer::render() {
  end_frame();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

const ImDrawData& ImGuiLayer::end_frame() {
  ImGui::SetCurrentContext(context_);
  ImGui::Render();
  return *ImGui::GetDrawData();
}

void ImGuiLayer::draw(std::vector<ImDrawList*> lists) {
  ImGui::SetCurrentContext(context_);
  ImDrawData data = draw_data_of(*ImGui::GetDrawData(), lists);
  ImGui_ImplOpenGL3_RenderDrawData(&data);
}

}  // namespace divesim::render
