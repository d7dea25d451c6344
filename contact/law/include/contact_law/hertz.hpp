#pragma once
// Hertz's elastic normal law for one contact point (Johnson, Contact Mechanics, 1985, ch. 4):
//   F = k delta^(3/2),  energy (2/5) k delta^(5/2),  dF/ddelta = (3/2) k delta^(1/2),
//   k = 4/3 E* sqrt(R*),  1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b.
// The effective radius R* of a contact is the user's modelling choice (each user documents
// its own: contact/hertz_coulomb per pair type, plugins/rigid_cavity for a body on a wall).
namespace tendril::contact_law {

struct Elastic {
  double E = 0;   // Young's modulus
  double nu = 0;  // Poisson's ratio
};

// 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b (an infinite E is a rigid body).
double effective_modulus(const Elastic& a, const Elastic& b);

// Mindlin's effective shear modulus, 1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b with G = E/(2(1+nu))
// (Johnson 1985, eq. 7.27), for the tangential stiffness of a Hertz contact.
double effective_shear_modulus(const Elastic& a, const Elastic& b);

// k = 4/3 E* sqrt(R*).
double hertz_constant(double effective_modulus, double effective_radius);

struct HertzResponse {
  double energy = 0;     // (2/5) k delta^(5/2)
  double force = 0;      // k delta^(3/2), repulsive
  double stiffness = 0;  // dF/ddelta = (3/2) k delta^(1/2)
};

// Zero for delta <= 0 (no contact).
HertzResponse hertz(double k, double delta);

// Contact radius a = sqrt(R* delta) and Mindlin's tangential stiffness k_t = 8 G* a.
double contact_radius(double effective_radius, double delta);
double mindlin_tangential_stiffness(double effective_shear_modulus, double effective_radius, double delta);

}  // namespace tendril::contact_law
