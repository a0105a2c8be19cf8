// The words of the settings a person types or reads: criteria, step patterns,
// mirror modes, where the mirror choice is made, 3D layouts and camera
// presets. Each is parsed and printed here, once, for the CLI, the GUI's
// command line and settings, and project files, with one plain-words line per
// word for help texts and tooltips. A word not in the list gets one message
// naming the setting and the valid words.
#pragma once

#include "analysis/MatchSettings.h"
#include "features/Criterion.h"
#include "match/StepPattern.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace md::analysis {

// How the 3D view places the two dancers (a view setting, named here so the
// GUI's command line and project files share the words).
enum class ViewLayout { SideBySide, Overlay, Ghost };
enum class CameraPreset { Front, Side, Top, Follow };

template <class E>
struct Word {
  E value;
  std::string_view name;     // what is typed: "either"
  std::string_view meaning;  // plain words: "as recorded or reflected, whichever is closer"
};

// The words of each kind, in the order help texts list them.
const std::vector<Word<features::Criterion>>& words(features::Criterion);
const std::vector<Word<match::StepPattern>>& words(match::StepPattern);
const std::vector<Word<MatchSettings::Mirror>>& words(MatchSettings::Mirror);
const std::vector<Word<MatchSettings::MirrorChoice>>& words(MatchSettings::MirrorChoice);
const std::vector<Word<ViewLayout>>& words(ViewLayout);
const std::vector<Word<CameraPreset>>& words(CameraPreset);

template <class E>
std::string_view nameOf(E value) {
  for (const auto& w : words(E{}))
    if (w.value == value) return w.name;
  return "?";
}

template <class E>
std::string_view meaningOf(E value) {
  for (const auto& w : words(E{}))
    if (w.value == value) return w.meaning;
  return {};
}

// Case-insensitive.
template <class E>
std::optional<E> tryParseWord(std::string_view text) {
  for (const auto& w : words(E{})) {
    if (w.name.size() != text.size()) continue;
    bool same = true;
    for (size_t k = 0; k < text.size() && same; ++k) {
      const char c =
          text[k] >= 'A' && text[k] <= 'Z' ? static_cast<char>(text[k] - 'A' + 'a') : text[k];
      same = c == w.name[k];
    }
    if (same) return w.value;
  }
  return std::nullopt;
}

// "off, on or either".
template <class E>
std::string wordList() {
  const auto& ws = words(E{});
  std::string s;
  for (size_t k = 0; k < ws.size(); ++k)
    s += (k == 0 ? "" : k + 1 == ws.size() ? " or " : ", ") + std::string(ws[k].name);
  return s;
}

// Throws std::invalid_argument: "<setting>: 'x' is not a <kind>; use off, on or either".
[[noreturn]] void unknownWord(std::string_view setting, std::string_view text,
                              std::string_view kind, const std::string& valid);

template <class E>
E parseWord(std::string_view text, std::string_view setting);

// What each kind is called in messages ("mirror mode").
std::string_view kindName(features::Criterion);
std::string_view kindName(match::StepPattern);
std::string_view kindName(MatchSettings::Mirror);
std::string_view kindName(MatchSettings::MirrorChoice);
std::string_view kindName(ViewLayout);
std::string_view kindName(CameraPreset);

template <class E>
E parseWord(std::string_view text, std::string_view setting) {
  if (auto v = tryParseWord<E>(text)) return *v;
  unknownWord(setting, text, kindName(E{}), wordList<E>());
}

}  // namespace md::analysis
