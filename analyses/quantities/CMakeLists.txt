tendril_add_plugin(quantities SOURCES plugin.cpp quantities_observer.cpp TYPES "observer quantities")
