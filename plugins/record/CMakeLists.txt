facsrig_plugin(record SOURCES record_plugin.cpp LIBS facsrig_session)
