target_sources(keyswarm_geometry PRIVATE
    shape.h shape.cpp
    bezier_path.h bezier_path.cpp
    shape_error.h
    shape_validation.h shape_validation.cpp
    shape_fit.h shape_fit.cpp
    morph.h morph.cpp
    morph_correspondence.h morph_correspondence.cpp
    ring_nesting.h ring_nesting.cpp
    polygon_union.h polygon_union.cpp
    path_booleans.h path_booleans.cpp
    ring_simplification.h ring_simplification.cpp
    sampling.h sampling.cpp
    poisson_disk_fill.h poisson_disk_fill.cpp
    assignment.h assignment.cpp parallel_for.h
    hungarian.h hungarian.cpp
    mesh.h mesh.cpp mesh_soup_reader.h mesh_soup_reader.cpp
    mesh_sampling.h mesh_sampling.cpp
    volume.h volume.cpp
    extrusion.h extrusion.cpp
    color_raster.h color_raster.cpp
    cdt_domains.h
)

# CGAL's arrangement iterators downcast DCEL records to the derived face type by design, which
# UBSan's vptr check reports as undefined, and with the sanitizers GCC 12 sees a false
# maybe-uninitialized in CGAL's Epic_converter; the union's own code is still checked by ASan and
# the rest of UBSan.
if(KEYSWARM_SANITIZE)
    set_source_files_properties(polygon_union.cpp path_booleans.cpp TARGET_DIRECTORY keyswarm_geometry
        PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr;-Wno-maybe-uninitialized")
endif()

# Neither flag changes a computed value; without them GCC keeps the fill's candidate loops scalar
# (sqrt may set errno, a comparison may trap).
set_source_files_properties(poisson_disk_fill.cpp TARGET_DIRECTORY keyswarm_geometry
    PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
