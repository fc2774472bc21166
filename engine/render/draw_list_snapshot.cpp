#include "render/draw_list_snapshot.hpp"

#include <cstring>

namespace divesim::render {
namespace {

template <typename T>
void append_bytes(std::vector<std::uint8_t>& out, const T& value) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(&value);
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

std::vector<std::uint8_t> command_bytes(const std::vector<ImDrawList*>& lists) {
  std::vector<std::uint8_t> out;
  for (const ImDrawList* l : lists) {
    append_bytes(out, l->VtxBuffer.Size);
    for (const ImDrawCmd& c : l->CmdBuffer) {
      append_bytes(out, c.ClipRect);
      append_bytes(out, c.TextureId);
      append_bytes(out, c.VtxOffset);
      append_bytes(out, c.IdxOffset);
      append_bytes(out, c.ElemCount);
    }
  }
  return out;
}

}  // namespace

bool DrawListSnapshot::same_as(const std::vector<ImDrawList*>& lists) const {
  std::size_t vtx = 0, idx = 0;
  for (const ImDrawList* l : lists) {
    const auto nv = static_cast<std::size_t>(l->VtxBuffer.Size),
               ni = static_cast<std::size_t>(l->IdxBuffer.Size);
    if (vtx + nv > vertices_.size() || idx + ni > indices_.size()) return false;
    if (nv > 0 && std::memcmp(vertices_.data() + vtx, l->VtxBuffer.Data, nv * sizeof(ImDrawVert)) != 0)
      return false;
    if (ni > 0 && std::memcmp(indices_.data() + idx, l->IdxBuffer.Data, ni * sizeof(ImDrawIdx)) != 0)
      return false;
    vtx += nv;
    idx += ni;
  }
  return vtx == vertices_.size() && idx == indices_.size() && command_bytes(lists) == commands_;
}

void DrawListSnapshot::take(const std::vector<ImDrawList*>& lists) {
  vertices_.clear();
  indices_.clear();
  for (const ImDrawList* l : lists) {
    vertices_.insert(vertices_.end(), l->VtxBuffer.Data, l->VtxBuffer.Data + l->VtxBuffer.Size);
    indices_.insert(indices_.end(), l->IdxBuffer.Data, l->IdxBuffer.Data + l->IdxBuffer.Size);
  }
  commands_ = command_bytes(lists);
}

ImDrawData draw_data_of(const ImDrawData& frame, std::vector<ImDrawList*>& lists) {
  ImDrawData d;
  d.Valid = true;
  d.CmdLists = lists.data();
  d.CmdListsCount = static_cast<int>(lists.size());
  for (const ImDrawList* l : lists) {
    d.TotalVtxCount += l->VtxBuffer.Size;
    d.TotalIdxCount += l->IdxBuffer.Size;
  }
  d.DisplayPos = frame.DisplayPos;
  d.DisplaySize = frame.DisplaySize;
  d.FramebufferScale = frame.FramebufferScale;
  return d;
}

}  // namespace divesim::render
