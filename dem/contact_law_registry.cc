#include "dem/contact_law_registry.h"

#include "common/errors.h"

namespace torshear::dem
{
  namespace internal
  {
    template <std::size_t I = 0>
    bool try_make(const std::string &wanted, ActiveLaw &out)
    {
      if constexpr (I < std::variant_size_v<ActiveLaw>)
        {
          using Law = std::variant_alternative_t<I, ActiveLaw>;
          if (Law::name() == wanted)
            {
              out = Law{};
              return true;
            }
          return try_make<I + 1>(wanted, out);
        }
      else
        return false;
    }

    template <std::size_t I = 0>
    void collect_names(std::vector<std::string> &names)
    {
      if constexpr (I < std::variant_size_v<ActiveLaw>)
        {
          names.push_back(std::variant_alternative_t<I, ActiveLaw>::name());
          collect_names<I + 1>(names);
        }
    }
  } // namespace internal

  ActiveLaw make_law(const LawChoice &choice)
  {
    const std::string wanted = choice.normal + "/" + choice.damping + "/" +
                               choice.tangential + "/" + choice.rolling;
    ActiveLaw law;
    if (internal::try_make(wanted, law))
      return law;
    std::string known;
    for (const auto &n : registered_law_names())
      known += (known.empty() ? "" : ", ") + n;
    throw InputError("'dem/contact' combination " + wanted +
                     " (normal/damping/tangential/rolling) is not supported; "
                     "supported: {" +
                     known + "}.");
  }

  std::vector<std::string> registered_law_names()
  {
    std::vector<std::string> names;
    internal::collect_names(names);
    return names;
  }

  std::string law_name(const ActiveLaw &law)
  {
    return std::visit([](const auto &l) { return l.name(); }, law);
  }
} // namespace torshear::dem
