// ColumnTable (core/src/column_table.cpp): columns appear in the order they are first reported,
// earlier rows leave new columns empty, and a resumed table keeps exactly the rows before the
// resume step.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "tendril/column_table.hpp"
#include "tendril/output.hpp"

using namespace tendril;

TEST(ColumnTable, ColumnsAppearAsReportedAndEarlierRowsStayEmpty) {
  ColumnTable t({"step", "t"});
  t.begin_row("0,0");
  t.put("a", 1.5);
  t.begin_row("1,0.1");
  t.put("b", 2);
  t.put("a", -3);
  t.begin_row("2,0.2");
  EXPECT_EQ(t.text(), "step,t,a,b\n0,0,1.5,\n1,0.1,-3,2\n2,0.2,,\n");
}

TEST(ColumnTable, ResumeKeepsRowsBeforeTheStepAndRefusesOtherLeads) {
  const std::string path = (std::filesystem::temp_directory_path() / ("column_table_" + std::to_string(::getpid()) + ".csv")).string();
  write_file_atomic(path, "step,t,a,b\n0,0,1,\n1,0.5,2,4\n2,1,3,9\n", false);
  ColumnTable t({"step", "t"});
  t.resume_from(path, 2);  // keeps steps 0 and 1
  t.begin_row("2,1");
  t.put("c", 7);
  EXPECT_EQ(t.text(), "step,t,a,b,c\n0,0,1,,\n1,0.5,2,4,\n2,1,,,7\n");

  ColumnTable other({"step", "time"});  // another table's file: not taken
  other.resume_from(path, 2);
  other.begin_row("2,1");
  EXPECT_EQ(other.text(), "step,time\n2,1\n");
  std::remove(path.c_str());
}
