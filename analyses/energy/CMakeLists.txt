tendril_add_plugin(energy SOURCES plugin.cpp energy_observer.cpp TYPES "observer energy")
