# dem/contact: contact laws (docs/dem/contact-laws.md). The slot models and their composition are
# header-only; registry.cpp holds the closed table of supported combinations (parse, validate,
# make_contact_law), hence a STATIC library.
add_library(chute_dem_contact STATIC registry.cpp coarse_graining.cpp)
target_link_libraries(chute_dem_contact PUBLIC chute_dem_types)
chute_target_defaults(chute_dem_contact)
