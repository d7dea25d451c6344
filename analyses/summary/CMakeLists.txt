tendril_add_plugin(summary SOURCES plugin.cpp summary_observer.cpp json.cpp TYPES "observer summary")
