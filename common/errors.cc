#include "common/errors.h"

namespace torshear
{
  std::string out_of_range_message(const std::string &path,
                                   const std::string &value,
                                   const std::string &unit,
                                   const std::string &range,
                                   const std::string &hint)
  {
    std::string message = "'" + path + "' = " + value + " [" + unit +
                          "] is outside the allowed range " + range + ".";
    if (!hint.empty())
      message += " Hint: " + hint;
    return message;
  }
} // namespace torshear
