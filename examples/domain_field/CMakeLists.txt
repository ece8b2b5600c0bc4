# Example of the 2.5D analysis (domain_field.h, doc/pages/domain_field.md): CGAL's eight.off
# (genus 2) with a harmonic field, the contour picture written as domain_field_eight.svg.
sma_add_example(domain_field domain_field.cpp "${SMA_DATA_DIR}/meshes/eight.off" domain_field_eight.svg)
