tendril_add_plugin(rigid_cavity SOURCES rigid_cavity.cpp plugin.cpp TYPES "interaction rigid_cavity")
