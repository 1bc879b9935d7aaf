// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_CORE_CONSTANTS_H
#define PROMINENT_CORE_CONSTANTS_H

namespace prominent {
inline constexpr double pi = 3.14159265358979323846;
}

#endif  // PROMINENT_CORE_CONSTANTS_H
