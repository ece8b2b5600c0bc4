// Included by the generated main of each test family (sma_add_test_family() in
// test/CMakeLists.txt), after BOOST_TEST_MODULE and boost/test/unit_test.hpp.
//
// Each CTest test of a family runs one suite (--run_test=NAME): a case written outside every
// suite would run under none of them, so the module refuses to start when there is one.

#ifndef SMA_TEST_FAMILY_MAIN_H
#define SMA_TEST_FAMILY_MAIN_H

#include <boost/test/tree/traverse.hpp>
#include <boost/test/tree/visitor.hpp>

#include <stdexcept>
#include <string>

struct Top_level_cases : boost::unit_test::test_tree_visitor
{
  std::string names;
  void visit(const boost::unit_test::test_case& c) override
  {
    if (c.p_parent_id == boost::unit_test::framework::master_test_suite().p_id)
      names += " " + c.p_name.get();
  }
};

struct Every_case_in_a_suite_of_its_own
{
  Every_case_in_a_suite_of_its_own()
  {
    Top_level_cases found;
    boost::unit_test::traverse_test_tree(boost::unit_test::framework::master_test_suite(), found, true);
    if (!found.names.empty())
      throw std::logic_error("test cases outside every suite (put them in their file's "
                             "BOOST_AUTO_TEST_SUITE):" + found.names);
  }
};

BOOST_TEST_GLOBAL_FIXTURE(Every_case_in_a_suite_of_its_own);

#endif
