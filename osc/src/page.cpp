// The browser surface's page layout (page.hpp), read from the patch's [osc] table.
#include "versor/osc/page.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

namespace versor::osc {

PageLayout page_layout(const scene::Patch& p) {
  PageLayout out;
  nlohmann::ordered_json j;
  j["title"] = p.name.empty() ? p.file.stem().string() : p.name;
  auto sounding = nlohmann::json::array();
  for (const auto& v : p.voices)
    if (std::find(sounding.begin(), sounding.end(), v.entity) == sounding.end()) sounding.push_back(v.entity);
  j["sounding"] = sounding;
  j["controls"] = nullptr;
  const std::string at = (p.osc.at.file.empty() ? p.file.string() : p.osc.at.file) + ":" +
                         std::to_string(p.osc.at.line) + ": [osc] page";
  toml::table t;
  if (p.osc.given) {
    try {
      t = toml::parse(p.osc.toml);
    } catch (const toml::parse_error&) {
      // the table's syntax is reported by the other readers of [osc] (adm.cpp)
    }
  }
  if (const auto* page = t.get("page")) {
    const auto* list = page->as_array();
    if (!list) out.errors.push_back(at + ": a list of tables ([[osc.page]] address = \"/...\", label, group)");
    auto controls = nlohmann::ordered_json::array();
    for (std::size_t k = 0; list && k < list->size(); ++k) {
      const auto* e = (*list)[k].as_table();
      const std::string where = at + "[" + std::to_string(k) + "]";
      if (!e) {
        out.errors.push_back(where + ": a table (address = \"/...\", label, group)");
        continue;
      }
      for (auto&& [key, v] : *e)
        if (key.str() != "address" && key.str() != "label" && key.str() != "group")
          out.errors.push_back(where + ": unknown key " + std::string(key.str()) + " (address, label, group)");
      const auto address = (*e)["address"].value<std::string>();
      if (!address || address->empty() || address->front() != '/') {
        out.errors.push_back(where + " address: an OSC address, e.g. \"/voice/tone/frequency\"");
        continue;
      }
      nlohmann::ordered_json c{{"address", *address}};
      for (const char* key : {"label", "group"})
        if (const auto* v = e->get(key)) {
          if (const auto s = v->value<std::string>())
            c[key] = *s;
          else
            out.errors.push_back(where + " " + key + ": a string");
        }
      controls.push_back(std::move(c));
    }
    if (list) j["controls"] = std::move(controls);
  }
  out.json = j.dump();
  return out;
}

}  // namespace versor::osc
