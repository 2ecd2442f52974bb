# ELAN (.eaf) annotation documents: import and export of time-aligned tiers.
dv_add_plugin(dvplugin_elan SOURCES elanplugin.cpp elanplugin.h eaf.cpp eaf.h plugin.json LIBS Qt6::Core)
