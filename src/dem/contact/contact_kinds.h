// The kinds of contact one contact law serves. A bed of one species has one kind for its
// particle pairs and one against the boundaries; S species have S^2 kinds of particle pair
// (species a against b is kind a S + b) and S against the boundaries (kind a). A kind has
// its coefficients (a ContactModel: a species' own, or an unlike pair's, mixed from the two
// species' unless the scene sets them) and its bodies' elastic constants.
//
// Where the bodies of a kind differ in size (a size distribution), R* and m* vary from
// contact to contact: each contact then carries its own (ContactBatch::pairing), and a
// kind's ContactPairProperties are those of its smallest bodies, whose contact is the
// shortest and sets the time step (Hertz's contact time goes like r).
#pragma once

#include "src/dem/contact/contact_batch.h"
#include "src/dem/contact/contact_model.h"

#include <cstddef>
#include <vector>

namespace graindamp
{
  struct ContactKinds
  {
    std::vector<ContactModel>          models;
    std::vector<ContactPairProperties> pairs;
    bool                               sizes_vary = false;

    // One kind of bodies all alike.
    static ContactKinds
    one(const ContactModel &model, const ContactPairProperties &pair)
    {
      return {{model}, {pair}, false};
    }
    std::size_t
    size() const
    {
      return pairs.size();
    }
    // Whether each contact carries its kind and bodies (ContactPairing): more than one
    // kind, or sizes that vary.
    bool
    per_contact() const
    {
      return size() > 1 || sizes_vary;
    }
    // Part class Part's coefficients for kind k.
    template <class Part>
    const typename Part::Coefficients &
    coefficients(const std::size_t k) const
    {
      return models[k].coefficients<Part>();
    }
  };
} // namespace graindamp
