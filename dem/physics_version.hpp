// The version of the embedded DEM's physics, part of every run cache key of the embedded
// engine. Bump it in the same commit as any change that makes a run's time series differ
// (contact arithmetic, integration order, wall geometry, settling), and remake the run
// manifests (docs/data-and-caches.md): finished runs of the old physics are then never
// mistaken for runs of the new. Changes that leave every result bit-identical keep it.
#pragma once

namespace vibcon::dem {

inline constexpr const char* physics_version = "embedded-dem-1";

}  // namespace vibcon::dem
