// lecosim::coupler - run-time selection of models by name (cf. OpenFOAM's run-time selection
// tables), as one generic value type instead of a global table per model family: the built-in
// tables are returned by functions (dragLaws(), porosityStrategies(), averagingSchemes()); a caller
// that wants its own model copies a table and add()s to it.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lecosim/coupler/error.hpp"

namespace lecosim::coupler {

/// "a, b, c": names for messages.
inline std::string joinedNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// Table name -> factory of a `Base` built from `Args...`.
template <class Base, class... Args>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>(Args...)>;

  /// `kind` names the model family in messages ("drag law"); `keyword` is the configuration key
  /// that selects it ("dragLaw").
  Registry(std::string kind, std::string keyword)
      : kind_(std::move(kind)), keyword_(std::move(keyword)) {}

  /// Adds a model; a name registered twice is a programming error (std::logic_error).
  Registry& add(const std::string& name, Factory factory) {
    assert(factory);
    if (!table_.emplace(name, std::move(factory)).second)
      throw std::logic_error(kind_ + " '" + name + "' is registered twice");
    return *this;
  }

  /// Builds the model called `name`; an unknown name throws InputError listing the valid names.
  std::unique_ptr<Base> create(const std::string& name, Args... args) const {
    const auto it = table_.find(name);
    if (it == table_.end()) {
      throw InputError(keyword_ + " = '" + name + "': unknown " + kind_ + "; valid " + kind_ +
                       " names are: " + joinedNames(names()));
    }
    return it->second(std::forward<Args>(args)...);
  }

  bool contains(const std::string& name) const { return table_.count(name) != 0; }

  /// All names, sorted.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    out.reserve(table_.size());
    for (const auto& entry : table_) out.push_back(entry.first);
    return out;
  }

  const std::string& kind() const { return kind_; }
  const std::string& keyword() const { return keyword_; }

 private:
  std::string kind_;
  std::string keyword_;
  std::map<std::string, Factory> table_;  // sorted: names() needs no sort
};

/// Factory of a model type constructed from the registry's arguments.
template <class Model, class Base, class... Args>
typename Registry<Base, Args...>::Factory factoryOf() {
  return [](Args... args) -> std::unique_ptr<Base> {
    return std::make_unique<Model>(std::forward<Args>(args)...);
  };
}

}  // namespace lecosim::coupler
