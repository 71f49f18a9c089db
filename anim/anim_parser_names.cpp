// SPDX-License-Identifier: Apache-2.0
// Name resolution for the animation parser: objects, components and their joint instances,
// primitive indices, with the nearest known name suggested for a misspelt one.
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "anim/anim_parser_impl.h"
#include "core/suggest.h"

namespace clay::anim::detail {

std::string baseName(const SceneComponent& c) {
  if (!c.definition.empty()) return c.definition;
  const auto slash = c.name.find('/');
  std::string name = slash == std::string::npos ? c.name : c.name.substr(slash + 1);
  return name.substr(0, name.find('#'));
}

int AnimParser::findObject(std::string_view name) const {
  for (size_t i = 0; i < scene_.objects.size(); ++i) {
    if (scene_.objects[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Words AnimParser::objectNames() const {
  Words names;
  for (const auto& o : scene_.objects) names.push_back(o.name);
  return names;
}

Words AnimParser::componentCandidates(int o) const {
  Words names;
  for (int c : scene_.objects[o].components) {
    const SceneComponent& sc = scene_.components[c];
    const std::string base = baseName(sc);
    if (!contains(names, base)) names.push_back(base);
    if (sc.name.find('#') != std::string::npos)
      names.push_back(sc.name.substr(sc.name.find('/') + 1));
  }
  return names;
}

std::vector<int> AnimParser::components(std::string_view what, bool single) {
  const Token& t = ts_.peek();
  if (t.kind != TokenKind::Word) {
    ts_.fail(t, fmt::format("expected {}, found {}", what, describe(t)));
  }
  const Token tok = ts_.take();
  std::string name = tok.text;
  int object = object_;
  const auto slash = name.find('/');
  if (slash != std::string::npos) {
    const std::string objName = name.substr(0, slash);
    object = findObject(objName);
    if (object < 0) {
      ts_.fail(tok, fmt::format("unknown object '{}'{}", abbreviate(objName),
                                didYouMean(objName, objectNames())));
    }
    name = name.substr(slash + 1);
    if (name.empty()) ts_.fail(tok, fmt::format("expected a component name after '{}/'", objName));
  } else if (object < 0) {
    if (isStatementWord(name)) {
      ts_.fail(tok, fmt::format("expected {}, found the keyword `{}`", what, name));
    }
    if (scene_.objects.size() != 1) {
      ts_.fail(tok, fmt::format("'{}' needs its object here: write 'Object/{}' or put the "
                                "statement in an `object` section",
                                abbreviate(name), abbreviate(name)));
    }
    object = 0;
  }
  size_t instance = 0;  // 0: every instance
  const auto hash = name.find('#');
  if (hash != std::string::npos) {
    const std::string digits = name.substr(hash + 1);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
        digits.size() > 6 || digits[0] == '0') {
      ts_.fail(tok, fmt::format("expected an instance number 1, 2, ... after '#' in '{}'",
                                abbreviate(tok.text)));
    }
    instance = std::stoul(digits);
    name = name.substr(0, hash);
  }
  const SceneObject& obj = scene_.objects[object];
  std::vector<int> found;
  for (int c : obj.components) {
    if (baseName(scene_.components[c]) == name) found.push_back(c);
  }
  if (found.empty()) {
    if (slash == std::string::npos && hash == std::string::npos && isStatementWord(name)) {
      ts_.fail(tok, fmt::format("expected {}, found the keyword `{}`", what, name));
    }
    ts_.fail(tok, fmt::format("unknown component '{}' in object '{}'{}", abbreviate(name), obj.name,
                              didYouMean(name, componentCandidates(object))));
  }
  if (instance > found.size()) {
    ts_.fail(tok, fmt::format("'{}' has {} instance{}, so '#{}' does not exist", name, found.size(),
                              found.size() == 1 ? "" : "s", instance));
  }
  if (instance > 0) return {found[instance - 1]};
  if (single && found.size() > 1) {
    ts_.fail(tok, fmt::format("'{}' has {} instances in object '{}': name one of them, "
                              "'{}#1' ... '{}#{}'",
                              name, found.size(), obj.name, name, name, found.size()));
  }
  return found;
}

int AnimParser::primitiveIndex(int component) {
  const SceneComponent& c = scene_.components[component];
  const auto count = static_cast<double>(c.primitiveCount);
  const Token t = number(fmt::format("the index of a primitive of '{}'", c.name));
  if (t.number != std::floor(t.number)) {
    ts_.fail(t, fmt::format("a primitive index must be a whole number, found {}", t.text));
  }
  if (t.number < 0.0 || t.number >= count) {
    ts_.fail(t, fmt::format("primitive index {} is out of range: '{}' has {} primitive{}{}", t.text,
                            c.name, c.primitiveCount, c.primitiveCount == 1 ? "" : "s",
                            c.primitiveCount == 0
                                ? ""
                                : fmt::format(" (indices 0 to {})", c.primitiveCount - 1)));
  }
  return static_cast<int>(t.number);
}
}  // namespace clay::anim::detail
