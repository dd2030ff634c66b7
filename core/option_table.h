// One table per options struct: every field is declared once, with its dotted config key, its
// text form, its range and a line of help, and that table drives everything that reads or writes
// options: the YAML config, `--set key=value`, the CLI flags that mirror config keys, the resolved
// config a run writes, the config hash, and the struct's own Validate() (in the spirit of COLMAP's
// OptionManager, with the ranges in the table so that they are checked in one place).
//
// Keys are full config paths ("solver.fit2d.angle_divisions", "render.noise"): a table is made
// with the prefix of the struct it describes, and a parent table nests its children's tables, so
// that every message names the key a user types:
//   "render.noise = 110: must be in [0, 100]".
//
// Example:
//   const OptionTable<SilhouetteOptions>& SilhouetteOptionsTable() {
//     static const auto* table = [] {
//       auto* t = new OptionTable<SilhouetteOptions>("solver.silhouette");
//       t->Double("threshold", &SilhouetteOptions::threshold, InRange(0, 442), "colour distance");
//       return t;
//     }();
//     return *table;
//   }
//   Status SilhouetteOptions::Validate() const { return SilhouetteOptionsTable().Validate(*this); }
#pragma once

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/status.h"
#include "core/text_parse.h"

namespace silmocap {

// The numeric range of an option. Bounds are inclusive unless marked open.
struct OptionRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  bool Contains(double v) const;
  // "must be in [0, 100]", "must be >= 2", "must be > 0", "must be in (0, 1]".
  std::string Describe() const;
};
inline OptionRange InRange(double lo, double hi) { return {lo, hi, false, false}; }
inline OptionRange InRangeOpenMin(double lo, double hi) { return {lo, hi, true, false}; }
inline OptionRange InRangeOpenMax(double lo, double hi) { return {lo, hi, false, true}; }
inline OptionRange AtLeast(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, false};
}
inline OptionRange Above(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), true, false};
}

// Text of a double that reads back to the same value (the shortest round trip).
std::string OptionDoubleText(double v);

// What a table knows about itself, without its struct type: for tests that walk every field of
// every options struct, and for documentation.
struct OptionTableInfo {
  std::string prefix;             // "solver.fit2d" ("" for a root table)
  int field_count = 0;            // data members of the struct (aggregate field count)
  int covered_fields = 0;         // of those, the members some entry reads and writes
  std::vector<std::string> keys;  // every key of the table, its children's included
  std::vector<std::shared_ptr<const OptionTableInfo>> children;  // nested tables
};

namespace option_table_internal {

// Converts to any type: aggregate initialisation T{AnyField{}, ...} is well-formed for at most as
// many initialisers as T has fields, which counts the fields (as Boost.PFR does). Only used in
// unevaluated context.
struct AnyField {
  template <typename U>
  operator U() const noexcept;  // NOLINT(google-explicit-constructor): declared only
};

template <typename T, typename... A>
constexpr int CountFields() {
  if constexpr (requires { T{A{}..., AnyField{}}; }) {
    return CountFields<T, A..., AnyField>();
  } else {
    return static_cast<int>(sizeof...(A));
  }
}

// A default-constructed instance, to measure member offsets from member pointers.
template <typename T>
const T& Probe() {
  static const T* probe = new T{};
  return *probe;
}

template <typename T, typename M>
size_t OffsetOf(M T::*member) {
  const T& p = Probe<T>();
  return static_cast<size_t>(reinterpret_cast<const char*>(&(p.*member)) -
                             reinterpret_cast<const char*>(&p));
}

inline std::string Join(std::string_view prefix, std::string_view name) {
  if (prefix.empty()) return std::string(name);
  return fmt::format("{}.{}", prefix, name);
}

}  // namespace option_table_internal

// Number of data members of the aggregate T.
template <typename T>
constexpr int AggregateFieldCount() {
  static_assert(std::is_aggregate_v<T>, "options structs are aggregates");
  return option_table_internal::CountFields<T>();
}

template <typename T>
class OptionTable {
 public:
  struct Entry {
    std::string key;   // full dotted config path
    std::string type;  // "integer", "number", "boolean", "text", "a | b | c": for help texts
    std::string help;  // meaning and unit, one line
    // Parses `text` into the field(s). The message says what was expected, without key or value.
    std::function<Status(T&, const std::string& text)> parse;
    // The canonical text of the current value (what parse reads back to the same value).
    std::function<std::string(const T&)> print;
    // The range check. The message is the violated constraint, without key or value.
    std::function<Status(const T&)> check;
    // False for a value that is absent (an optional option not given): not listed.
    std::function<bool(const T&)> present;
    // False for options that cannot change results (e.g. thread counts): left out of hashes.
    bool hashed = true;
  };

  // `prefix`: the config path of the struct ("solver.background"; "" for the root).
  explicit OptionTable(std::string prefix) : prefix_(std::move(prefix)) {}

  const std::string& prefix() const { return prefix_; }
  const std::vector<Entry>& entries() const { return entries_; }

  // ---- Declaring options (each returns the entry for further settings, e.g. hashed). ----

  template <typename Int>
  requires std::integral<Int> &&(!std::same_as<Int, bool>)
      Entry& Integer(std::string_view name, Int T::*member, OptionRange range, std::string help) {
    Entry e = MakeEntry(name, "integer", std::move(help), {Offset(member)});
    e.parse = [member](T& t, const std::string& text) {
      Int v{};
      if (!ParseInteger(text, &v)) return InvalidArgument("expected an integer");
      t.*member = v;
      return Status::Ok();
    };
    e.print = [member](const T& t) { return fmt::format("{}", t.*member); };
    e.check = [member, range](const T& t) {
      return range.Contains(static_cast<double>(t.*member))
                 ? Status::Ok()
                 : InvalidArgument("{}", range.Describe());
    };
    return Add(std::move(e));
  }

  Entry& Double(std::string_view name, double T::*member, OptionRange range, std::string help) {
    Entry e = MakeEntry(name, "number", std::move(help), {Offset(member)});
    e.parse = [member](T& t, const std::string& text) {
      double v = 0.0;
      if (!ParseFiniteDouble(text, &v)) return InvalidArgument("expected a finite number");
      t.*member = v;
      return Status::Ok();
    };
    e.print = [member](const T& t) { return OptionDoubleText(t.*member); };
    e.check = [member, range](const T& t) {
      return range.Contains(t.*member) ? Status::Ok() : InvalidArgument("{}", range.Describe());
    };
    return Add(std::move(e));
  }

  Entry& Bool(std::string_view name, bool T::*member, std::string help) {
    Entry e = MakeEntry(name, "boolean", std::move(help), {Offset(member)});
    e.parse = [member](T& t, const std::string& text) {
      if (!ParseBoolean(text, &(t.*member))) return InvalidArgument("expected true or false");
      return Status::Ok();
    };
    e.print = [member](const T& t) { return std::string(t.*member ? "true" : "false"); };
    e.check = [](const T&) { return Status::Ok(); };
    return Add(std::move(e));
  }

  // A text option; `non_empty_hint` (e.g. "must name a BVH file") makes "" an error.
  Entry& Text(std::string_view name,
              std::string T::*member,
              std::string help,
              const std::string& non_empty_hint = "") {
    Entry e = MakeEntry(name, "text", std::move(help), {Offset(member)});
    e.parse = [member](T& t, const std::string& text) {
      t.*member = text;
      return Status::Ok();
    };
    e.print = [member](const T& t) { return t.*member; };
    e.check = [member, non_empty_hint](const T& t) {
      if (!non_empty_hint.empty() && (t.*member).empty()) {
        return InvalidArgument("{}", non_empty_hint);
      }
      return Status::Ok();
    };
    return Add(std::move(e));
  }

  // An enum written by name. `parse_name` returns an error for an unknown name; `names` lists the
  // accepted names for the message ("collins | median | mog2 | knn").
  template <typename E, typename ParseFn, typename NameFn>
  Entry& Enum(std::string_view name,
              E T::*member,
              ParseFn parse_name,
              NameFn name_of,
              std::string names,
              std::string help) {
    Entry e = MakeEntry(name, names, std::move(help), {Offset(member)});
    e.parse = [member, parse_name, names](T& t, const std::string& text) {
      auto parsed = parse_name(text);
      if (!parsed.ok()) return InvalidArgument("expected one of {}", names);
      t.*member = *parsed;
      return Status::Ok();
    };
    e.print = [member, name_of](const T& t) { return std::string(name_of(t.*member)); };
    e.check = [](const T&) { return Status::Ok(); };
    return Add(std::move(e));
  }

  // Any other form (a size "640x480", a frame range, a body height that rebuilds a body). `covers`
  // lists the members it sets (OffsetOf), for the field walk; `check` may be empty.
  Entry& Custom(std::string_view name,
                std::vector<size_t> covers,
                std::string type,
                std::string help,
                std::function<Status(T&, const std::string&)> parse,
                std::function<std::string(const T&)> print,
                std::function<Status(const T&)> check = {}) {
    Entry e = MakeEntry(name, std::move(type), std::move(help), covers);
    e.parse = std::move(parse);
    e.print = std::move(print);
    e.check = check ? std::move(check) : [](const T&) { return Status::Ok(); };
    return Add(std::move(e));
  }

  // Every option of `child` (a table of the struct at `member`), with the child's own keys and
  // constraints.
  template <typename C>
  void Nest(C T::*member, const OptionTable<C>& child) {
    covered_.insert(Offset(member));
    for (const typename OptionTable<C>::Entry& c : child.entries()) {
      Entry e;
      e.key = c.key;
      e.type = c.type;
      e.help = c.help;
      e.hashed = c.hashed;
      e.parse = [member, f = c.parse](T& t, const std::string& text) { return f(t.*member, text); };
      e.print = [member, f = c.print](const T& t) { return f(t.*member); };
      e.check = [member, f = c.check](const T& t) { return f(t.*member); };
      if (c.present) e.present = [member, f = c.present](const T& t) { return f(t.*member); };
      CheckUnique(e.key);
      entries_.push_back(std::move(e));
    }
    for (const auto& c : child.constraints_) {
      constraints_.push_back([member, c](const T& t) { return c(t.*member); });
    }
    for (const auto& [key, reason] : child.rejected_) rejected_.emplace_back(key, reason);
    children_.push_back(child.Info());
  }

  // A cross-field constraint. Its message names the keys involved.
  void Constraint(std::function<Status(const T&)> check) {
    constraints_.push_back(std::move(check));
  }

  // A key that looks plausible but is not an option here: setting it fails with `reason`.
  void Reject(std::string key, std::string reason) {
    rejected_.emplace_back(std::move(key), std::move(reason));
  }

  // ---- Using the table. ----

  const Entry* Find(std::string_view key) const {
    for (const Entry& e : entries_) {
      if (e.key == key) return &e;
    }
    return nullptr;
  }

  // Sets one option from its text and checks that option's range. Errors:
  //   "render.nosie: unknown key", "render.noise = loud: expected a finite number",
  //   "render.noise = 110: must be in [0, 100]". On error *t is unchanged.
  Status Set(T* t, const std::string& key, const std::string& text) const {
    const Entry* e = Find(key);
    if (e == nullptr) {
      for (const auto& [rejected, reason] : rejected_) {
        if (rejected == key) return InvalidArgument("{}: {}", key, reason);
      }
      return InvalidArgument("{}: unknown key", key);
    }
    T candidate = *t;
    Status s = e->parse(candidate, text);
    if (s.ok()) s = e->check(candidate);
    if (!s.ok()) return Status(s.code(), fmt::format("{} = {}: {}", key, text, s.message()));
    *t = std::move(candidate);
    return Status::Ok();
  }

  // The ranges of every option, then the cross-field constraints; the first failure, e.g.
  // "solver.fit2d.angle_divisions = 0: must be in [2, 64]".
  Status Validate(const T& t) const {
    for (const Entry& e : entries_) {
      Status s = e.check(t);
      if (!s.ok()) {
        return Status(s.code(), fmt::format("{} = {}: {}", e.key, e.print(t), s.message()));
      }
    }
    for (const auto& c : constraints_) SILMOCAP_RETURN_IF_ERROR(c(t));
    return Status::Ok();
  }

  // (key, text) of every present option, in declaration order; with `hashed_only`, only the
  // options that can change results (what a config hash covers).
  std::vector<std::pair<std::string, std::string>> List(const T& t,
                                                        bool hashed_only = false) const {
    std::vector<std::pair<std::string, std::string>> out;
    out.reserve(entries_.size());
    for (const Entry& e : entries_) {
      if (e.present && !e.present(t)) continue;
      if (hashed_only && !e.hashed) continue;
      out.emplace_back(e.key, e.print(t));
    }
    return out;
  }

  std::shared_ptr<const OptionTableInfo> Info() const {
    auto info = std::make_shared<OptionTableInfo>();
    info->prefix = prefix_;
    info->field_count = AggregateFieldCount<T>();
    info->covered_fields = static_cast<int>(covered_.size());
    for (const Entry& e : entries_) info->keys.push_back(e.key);
    info->children = children_;
    return info;
  }

  // Offset of a member, for Custom's `covers`.
  template <typename M>
  static size_t Offset(M T::*member) {
    return option_table_internal::OffsetOf(member);
  }

 private:
  template <typename U>
  friend class OptionTable;

  Entry MakeEntry(std::string_view name,
                  std::string type,
                  std::string help,
                  const std::vector<size_t>& covers) {
    for (size_t offset : covers) covered_.insert(offset);
    Entry e;
    e.key = option_table_internal::Join(prefix_, name);
    e.type.swap(type);
    e.help.swap(help);
    return e;
  }

  Entry& Add(Entry e) {
    CheckUnique(e.key);
    entries_.push_back(std::move(e));
    return entries_.back();
  }

  void CheckUnique(const std::string& key) const {
    SILMOCAP_CHECK(std::none_of(
        entries_.begin(), entries_.end(), [&key](const Entry& e) { return e.key == key; }));
  }

  std::string prefix_;
  std::vector<Entry> entries_;
  std::vector<std::function<Status(const T&)>> constraints_;
  std::vector<std::pair<std::string, std::string>> rejected_;
  std::set<size_t> covered_;  // offsets of the members some entry sets
  std::vector<std::shared_ptr<const OptionTableInfo>> children_;
};

}  // namespace silmocap
