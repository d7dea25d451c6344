tendril_add_plugin(probe SOURCES plugin.cpp probe_observer.cpp TYPES "observer probe")
