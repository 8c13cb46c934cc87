#pragma once
/// Disturbance kinds register themselves: one file of harness/disturbance
/// (or of a user's own) holds a kind's key table and rules
/// (harness/config/disturbance_kind.h), its run-time class (disturbance.h)
/// and the line
///
///     FIVELINK_REGISTER_DISTURBANCE(MyClass, myKind());
///
/// which registers, at static-initialisation time, the kind's keys with the
/// scenario reader and `MyClass(const DisturbanceSpec&)` as its factory.
/// No other file changes: the library is linked whole wherever kinds must be
/// present, so a registration in a file nothing refers to is kept. A file
/// compiled with FIVELINK_BUILTIN_DISTURBANCE registers built-ins (in the
/// generated docs and the tests' lists); any other file, user kinds.
#include <memory>
#include <type_traits>

#include "harness/config/disturbance_kind.h"
#include "harness/disturbance/disturbance.h"

namespace fivelink::harness {

using DisturbanceFactory = std::unique_ptr<Disturbance> (*)(const DisturbanceSpec&);

/// Registers `kind` (marked built-in or not, with its file's name) and its
/// factory; throws std::logic_error on a duplicate name.
bool registerDisturbance(DisturbanceKind kind, DisturbanceFactory make, bool builtin, const char* source_file);
/// nullptr for a kind that is not registered.
DisturbanceFactory findDisturbanceFactory(const std::string& kind);

/// The loop hooks class D overrides: `&D::sense` names Disturbance's own
/// member, of type `void (Disturbance::*)(...)`, unless D (or a class between)
/// declares one. (An override must be public.)
template <class D>
constexpr DisturbanceHooks hooksOf() {
  return DisturbanceHooks{
      .sense = !std::is_same_v<decltype(&D::sense), decltype(&Disturbance::sense)>,
      .actuate = !std::is_same_v<decltype(&D::actuate), decltype(&Disturbance::actuate)>,
      .forces = !std::is_same_v<decltype(&D::applyForces), decltype(&Disturbance::applyForces)>};
}

/// The factory FIVELINK_REGISTER_DISTURBANCE registers for class D.
template <class D>
std::unique_ptr<Disturbance> makeDisturbanceOf(const DisturbanceSpec& spec) {
  static_assert(std::is_base_of_v<Disturbance, D>, "a disturbance kind's class derives from Disturbance");
  std::unique_ptr<Disturbance> d = std::make_unique<D>(spec);
  d->setHooks(hooksOf<D>());
  return d;
}

}  // namespace fivelink::harness

#define FIVELINK_DISTURBANCE_CONCAT_INNER(a, b) a##b
#define FIVELINK_DISTURBANCE_CONCAT(a, b) FIVELINK_DISTURBANCE_CONCAT_INNER(a, b)
#ifdef FIVELINK_BUILTIN_DISTURBANCE
#define FIVELINK_DISTURBANCE_IS_BUILTIN true
#else
#define FIVELINK_DISTURBANCE_IS_BUILTIN false
#endif
// The file's name only: the binary must not carry the source folder.
#ifdef __FILE_NAME__
#define FIVELINK_DISTURBANCE_SOURCE_FILE __FILE_NAME__
#else
#define FIVELINK_DISTURBANCE_SOURCE_FILE ""
#endif
/// FIVELINK_REGISTER_DISTURBANCE(Class, kind): Class derives from Disturbance
/// and is built from the entry's DisturbanceSpec; kind is a DisturbanceKind.
#define FIVELINK_REGISTER_DISTURBANCE(Class, kind)                                              \
  static const bool FIVELINK_DISTURBANCE_CONCAT(fivelink_disturbance_registered_, __LINE__) =   \
      ::fivelink::harness::registerDisturbance(kind, &::fivelink::harness::makeDisturbanceOf<Class>, \
                                               FIVELINK_DISTURBANCE_IS_BUILTIN, FIVELINK_DISTURBANCE_SOURCE_FILE)
