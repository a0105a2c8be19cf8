#include "body/Label.h"

#include "io/Take.h"

#include <cctype>
#include <map>

namespace md::body {

namespace {

struct Word {
  std::string text;                     // lower case
  bool capitals = true;                 // every letter was a capital ("LASI")
  bool capitals_then_small_lr = false;  // "ASISl": capitals and one small l/r at the end
};

bool isUpper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool isLower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool isAlnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

std::vector<Word> words(std::string_view label) {
  const std::string s = cleanMarkerName(std::string(label));
  std::vector<std::string> raw;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) raw.push_back(cur);
    cur.clear();
  };
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (!isAlnum(c)) {
      flush();
      continue;
    }
    if (!cur.empty()) {
      const char p = cur.back();
      const bool nextSmall = i + 1 < s.size() && isLower(s[i + 1]);
      // "ASISl": a last small l/r after capitals is a side letter, not a new word.
      const bool sideLetterEnds = nextSmall && (s[i + 1] == 'l' || s[i + 1] == 'r') &&
                                  (i + 2 >= s.size() || !isAlnum(s[i + 2]));
      if ((isLower(p) && isUpper(c)) || (isDigit(p) && isUpper(c)) ||
          (isUpper(p) && isUpper(c) && nextSmall && !sideLetterEnds))
        flush();
    }
    cur += c;
  }
  flush();
  std::vector<Word> out;
  for (const auto& r : raw) {
    Word w;
    int letters = 0;
    for (char c : r) {
      if (std::isalpha(static_cast<unsigned char>(c))) ++letters;
      if (isLower(c)) w.capitals = false;
      w.text += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    if (letters == 0) w.capitals = false;
    if (r.size() >= 3 && (r.back() == 'l' || r.back() == 'r')) {
      bool caps = true;
      for (size_t k = 0; k + 1 < r.size(); ++k) caps = caps && !isLower(r[k]);
      w.capitals_then_small_lr = caps && isUpper(r[r.size() - 2]);
    }
    out.push_back(std::move(w));
  }
  return out;
}

Side sideWord(const std::string& w) {
  if (w == "l" || w == "left" || w == "lt") return Side::Left;
  if (w == "r" || w == "right" || w == "rt") return Side::Right;
  return Side::None;
}

Side sideLetter(char c) { return c == 'l' ? Side::Left : c == 'r' ? Side::Right : Side::None; }

std::string join(const std::vector<Word>& w, size_t from, size_t to, size_t skip = SIZE_MAX) {
  std::string s;
  for (size_t k = from; k < to; ++k)
    if (k != skip) s += w[k].text;
  return s;
}

void add(std::vector<LabelReading>& out, Side side, std::string core, int rank) {
  if (core.empty()) return;
  for (auto& r : out)
    if (r.side == side && r.core == core) {
      if (rank < r.rank) r.rank = rank;
      return;
    }
  out.push_back({side, std::move(core), rank});
}

std::vector<LabelReading> readingsOf(const std::vector<Word>& w) {
  const size_t n = w.size();
  std::vector<LabelReading> out;
  if (n == 0) return out;
  bool anySideWord = false;
  for (const auto& x : w) anySideWord = anySideWord || sideWord(x.text) != Side::None;

  if (n >= 2) {
    const Side first = sideWord(w[0].text), last = sideWord(w[n - 1].text);
    if (first != Side::None) add(out, first, join(w, 1, n), 0);
    if (last != Side::None) add(out, last, join(w, 0, n - 1), first != Side::None ? 1 : 0);
    for (size_t i = 1; i + 1 < n; ++i) {
      const Side s = sideWord(w[i].text);
      if (s == Side::None) continue;
      add(out, s, join(w, 0, n, i), 1);
      add(out, s, join(w, i + 1, n), 2);
      break;  // the first inner side word only
    }
  }
  bool glued = false;
  if (!anySideWord) {
    const std::string& first = w[0].text;
    if (first.size() >= 2 && sideLetter(first[0]) != Side::None) {
      std::string core = first.substr(1) + join(w, 1, n);
      if (core.size() >= 2) {
        add(out, sideLetter(first[0]), std::move(core), 1);
        glued = true;
      }
    }
    const Word& lastWord = w[n - 1];
    if (lastWord.capitals_then_small_lr) {
      std::string core = join(w, 0, n - 1) + lastWord.text.substr(0, lastWord.text.size() - 1);
      add(out, sideLetter(lastWord.text.back()), std::move(core), 1);
      glued = true;
    }
  }
  add(out, Side::None, join(w, 0, n), anySideWord && !out.empty() ? 2 : glued ? 1 : 0);
  // A prefix word: one small letter other than l/r glued to a capitalised
  // name ("pSacrum", "pRightASI"), or a numbered subject or skeleton
  // ("Skeleton1_WaistLFront", "Bip01 L Thigh"): the readings of the rest, two
  // ranks lower.
  const std::string& w0 = w[0].text;
  const bool letterPrefix = w0.size() == 1 && !w[0].capitals && sideLetter(w0[0]) == Side::None;
  const bool numberedPrefix = w0.size() >= 3 && isDigit(w0.back()) &&
                              std::isalpha(static_cast<unsigned char>(w0.front())) != 0;
  if (n >= 2 && (letterPrefix || numberedPrefix))
    for (const auto& r : readingsOf(std::vector<Word>(w.begin() + 1, w.end())))
      add(out, r.side, r.core, r.rank + 2);
  return out;
}

}  // namespace

std::vector<std::string> labelWords(std::string_view label) {
  std::vector<std::string> out;
  for (auto& w : words(label)) out.push_back(std::move(w.text));
  return out;
}

std::vector<LabelReading> labelReadings(std::string_view label) { return readingsOf(words(label)); }

Side labelSide(std::string_view label) {
  const std::vector<Word> w = words(label);
  Side found = Side::None;
  for (const auto& r : labelReadings(label)) {
    if (r.side == Side::None) continue;
    // A glued letter names a side only in the capitals convention ("LASI"),
    // not in words that merely start with l or r ("Root", "lower").
    const bool trusted =
        r.rank == 0 || (!w.empty() && (w[0].capitals || w.back().capitals_then_small_lr));
    if (!trusted || r.rank > 1) continue;
    if (found != Side::None && found != r.side) return Side::None;
    found = r.side;
  }
  return found;
}

std::vector<std::pair<size_t, size_t>> sidePairs(const std::vector<std::string>& names) {
  std::map<std::string, std::pair<size_t, size_t>> byWords;  // 1-based, 0: none yet
  std::vector<std::string> order;
  for (size_t k = 0; k < names.size(); ++k) {
    const Side s = labelSide(names[k]);
    if (s == Side::None) continue;
    for (const auto& r : labelReadings(names[k])) {
      if (r.side != s) continue;
      auto [it, fresh] = byWords.try_emplace(r.core, 0, 0);
      if (fresh) order.push_back(r.core);
      size_t& slot = s == Side::Left ? it->second.first : it->second.second;
      if (slot == 0) slot = k + 1;
      break;
    }
  }
  std::vector<std::pair<size_t, size_t>> out;
  for (const auto& w : order)
    if (const auto& [l, r] = byWords[w]; l && r) out.emplace_back(l - 1, r - 1);
  return out;
}

const char* sideName(Side s) { return s == Side::Left ? "left" : s == Side::Right ? "right" : ""; }

}  // namespace md::body
