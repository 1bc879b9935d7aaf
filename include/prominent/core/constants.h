// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_CONSTANTS_H
#define PROMINENT_CORE_CONSTANTS_H

// Mathematical constants, defined once for the whole library.

namespace prominent {

/// the ratio of a circle's circumference to its diameter, to double precision.
inline constexpr double pi = 3.14159265358979323846;

}  // namespace prominent

#endif  // PROMINENT_CORE_CONSTANTS_H
