#ifndef TORSHEAR_DEM_HISTORY_SLOTS_H
#define TORSHEAR_DEM_HISTORY_SLOTS_H

#include <cstdint>

namespace torshear::dem
{
  /**
   * @brief Raw views of one set of contact-history arrays (a neighbour
   * list's, one per pair, or a wall's, one per particle): the tangential
   * spring xi [m], the rolling torque [N m] and the touching flag, loaded
   * into and stored from a law's History by slot index. Inline, for the
   * contact loops.
   */
  struct HistorySlots
  {
    double *sx, *sy, *sz, *rx, *ry, *rz;
    std::uint8_t *touching;

    /** @p Arrays has spring_x/y/z, roll_x/y/z and touching vectors. */
    template <class Arrays>
    explicit HistorySlots(Arrays &a)
      : sx(a.spring_x.data())
      , sy(a.spring_y.data())
      , sz(a.spring_z.data())
      , rx(a.roll_x.data())
      , ry(a.roll_y.data())
      , rz(a.roll_z.data())
      , touching(a.touching.data())
    {}

    template <class History>
    History load(const std::size_t k) const
    {
      return History{{sx[k], sy[k], sz[k]}, {rx[k], ry[k], rz[k]}};
    }

    template <class History>
    void store(const std::size_t k, const History &h) const
    {
      sx[k] = h.t.sx;
      sy[k] = h.t.sy;
      sz[k] = h.t.sz;
      rx[k] = h.r.mx;
      ry[k] = h.r.my;
      rz[k] = h.r.mz;
    }

    /** A slot that stops touching has its history zeroed, once. */
    void release(const std::size_t k) const
    {
      if (touching[k])
        {
          sx[k] = sy[k] = sz[k] = 0.0;
          rx[k] = ry[k] = rz[k] = 0.0;
          touching[k] = 0;
        }
    }
  };
} // namespace torshear::dem

#endif
