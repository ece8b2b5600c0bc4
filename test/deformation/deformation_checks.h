// Checks shared by the deformation tests (test_deformation.cpp, test_body_split.cpp).

#ifndef SMA_TEST_DEFORMATION_CHECKS_H
#define SMA_TEST_DEFORMATION_CHECKS_H

#include <CGAL/Surface_mesh_analysis/Invalid_input.h>

#include <boost/test/unit_test.hpp>

#include <functional>
#include <string>

namespace deformation_checks {

/// The message of the Invalid_input `f` throws, checked to be bad_parameter; "" when none.
inline std::string bad_parameter_message(const std::function<void()>& f)
{
  try {
    f();
  } catch (const CGAL::Surface_mesh_analysis::Invalid_input& e) {
    BOOST_CHECK(e.kind() == CGAL::Surface_mesh_analysis::Error_kind::bad_parameter);
    return e.what();
  }
  return "";
}

/// Whether `text` contains `part` (logged when it does not).
inline bool contains(const std::string& text, const std::string& part)
{
  const bool found = text.find(part) != std::string::npos;
  if (!found)
    BOOST_TEST_MESSAGE("'" << part << "' not in '" << text << "'");
  return found;
}

} // namespace deformation_checks

#endif // SMA_TEST_DEFORMATION_CHECKS_H
