tendril_add_plugin(energy SOURCES plugin.cpp energy_observer.cpp kinetic_energy.cpp TYPES "observer energy")
