# sitewalk_core: one sub-library per folder, gathered into one target for consumers.
add_library(sitewalk_core INTERFACE)
sitewalk_add_parts(sitewalk_core INTERFACE types store slam nav review)
