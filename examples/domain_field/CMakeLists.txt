# Example of the 2.5D analysis (domain_field.h): being built.
