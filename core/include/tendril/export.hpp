#pragma once
// Symbol visibility. Plugins are built with hidden visibility; only the entry point is exported.
#define TENDRIL_EXPORT __attribute__((visibility("default")))
