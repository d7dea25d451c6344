#pragma once
// A pair's lag (pair_contact.hpp) as plain numbers, for checkpoints. The lag is frozen at a
// step's beginning, so the state a step ends in is reported (energies, stick and slip) with the
// lag of that step's beginning; a resumed run restores it to report its first state as the
// uninterrupted run reported that step. Exact: the doubles are stored as they are.
#include <vector>

#include <contact_law/point_contact.hpp>

#include "pair_contact.hpp"

namespace tendril::hertz_coulomb {

inline constexpr int lag_values = max_pair_vertices + contact_law::lag_values + 2 + 2 + 1;
void append_lag(const PairLag& lag, std::vector<double>& out);
PairLag read_lag(const double* values);  // lag_values numbers

}  // namespace tendril::hertz_coulomb
