// GObject properties from a table of an element's C++ settings: each entry
// names a field (by an accessor), its range and blurb; its default is read
// from a default-constructed settings object, so the core's defaults are the
// only ones. Enum, string and 64-bit properties stay hand-written.
#pragma once

#include <cstddef>

#include <glib-object.h>

namespace turbinenav {

template <typename Owner, typename T>
struct FieldSpec {
  const char* name;
  const char* blurb;
  T min, max;
  T& (*ref)(Owner&);
};

template <typename Owner>
struct PropertyTable {
  const FieldSpec<Owner, double>* doubles;
  std::size_t n_doubles;
  const FieldSpec<Owner, int>* ints;
  std::size_t n_ints;
  const FieldSpec<Owner, bool>* bools;
  std::size_t n_bools;

  guint end(guint base) const { return base + n_doubles + n_ints + n_bools; }

  // Installs ids base, base + 1, ... in table order: doubles, ints, bools.
  void install(GObjectClass* klass, guint base, GParamFlags flags) const {
    Owner defaults{};
    guint id = base;
    for (std::size_t i = 0; i < n_doubles; ++i, ++id)
      g_object_class_install_property(
          klass, id,
          g_param_spec_double(doubles[i].name, doubles[i].name, doubles[i].blurb, doubles[i].min,
                              doubles[i].max, doubles[i].ref(defaults), flags));
    for (std::size_t i = 0; i < n_ints; ++i, ++id)
      g_object_class_install_property(
          klass, id,
          g_param_spec_int(ints[i].name, ints[i].name, ints[i].blurb, ints[i].min, ints[i].max,
                           ints[i].ref(defaults), flags));
    for (std::size_t i = 0; i < n_bools; ++i, ++id)
      g_object_class_install_property(
          klass, id,
          g_param_spec_boolean(bools[i].name, bools[i].name, bools[i].blurb, bools[i].ref(defaults),
                               flags));
  }

  // False when `id` is not one of the table's.
  bool set(Owner& owner, guint base, guint id, const GValue* value) const {
    if (id < base || id >= end(base)) return false;
    std::size_t i = id - base;
    if (i < n_doubles) {
      doubles[i].ref(owner) = g_value_get_double(value);
    } else if ((i -= n_doubles) < n_ints) {
      ints[i].ref(owner) = g_value_get_int(value);
    } else {
      bools[i - n_ints].ref(owner) = g_value_get_boolean(value) != FALSE;
    }
    return true;
  }

  bool get(Owner& owner, guint base, guint id, GValue* value) const {
    if (id < base || id >= end(base)) return false;
    std::size_t i = id - base;
    if (i < n_doubles) {
      g_value_set_double(value, doubles[i].ref(owner));
    } else if ((i -= n_doubles) < n_ints) {
      g_value_set_int(value, ints[i].ref(owner));
    } else {
      g_value_set_boolean(value, bools[i - n_ints].ref(owner));
    }
    return true;
  }
};

// A field of `Owner` as the accessor a FieldSpec stores.
#define TURBINENAV_FIELD(Owner, type, path) [](Owner& o) -> type& { return o.path; }

}  // namespace turbinenav
