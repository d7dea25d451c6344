// A shared library without the tendril_plugin_entry symbol.
#include <tendril/export.hpp>

extern "C" TENDRIL_EXPORT int tendril_test_not_a_plugin() { return 42; }
