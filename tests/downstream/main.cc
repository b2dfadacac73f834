// Uses the installed headers and libraries: the strict CSV reader and the
// DEM's random numbers (splitmix64, whose first output from state 0 is the
// published 0xe220a8397b1dcdaf, Steele, Lea & Flood 2014).
#include "common/csv_table.h"
#include "common/errors.h"
#include "dem/particle_insertion.h"

#include <cstdint>
#include <iostream>

int main()
{
  const auto t =
    torshear::CsvTable::parse("# units: s,m\nt,z\n0,1\n0.5,2.5\n", "inline");
  if (t.number(1, "z") != 2.5 || t.units()[1] != "m")
    {
      std::cerr << "CsvTable read the table wrongly\n";
      return 1;
    }
  try
    {
      torshear::CsvTable::parse("t,z\n0\n", "ragged");
      std::cerr << "a ragged row was accepted\n";
      return 1;
    }
  catch (const torshear::InputError &)
    {}
  std::uint64_t state = 0;
  const double u = torshear::dem::uniform01(state);
  const double expected = (0xe220a8397b1dcdafULL >> 11) * 0x1.0p-53;
  if (u != expected)
    {
      std::cerr << "uniform01 = " << u << ", expected " << expected << "\n";
      return 1;
    }
  std::cout << "downstream: torshear found, CSV and RNG as expected\n";
  return 0;
}
