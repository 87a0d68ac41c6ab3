#pragma once
// Published damping correlations of the first lateral slosh mode, as quoted in NASA SP-106
// ("The Dynamic Behavior of Liquids in Moving Containers", ed. H. N. Abramson, 1966, chapter 4,
// damping of liquid motions), with the constants as the project's issue 16 quotes them. All
// return the logarithmic decrement delta; the damping ratio is zeta = delta / (2 pi). Inputs
// in any one consistent unit system (nu length^2/time, R and h length, g length/time^2).
namespace slosh::verify {

/// Smooth-wall flat-bottom cylinder, Stephens et al.:
/// delta = 5.23 sqrt(nu) R^(-3/4) g^(-1/4) tanh(1.84 h/R)^(-1/4) (1 + 2 (1 - h/R) csch(3.68 h/R)).
double stephens_cylinder_decrement(double viscosity, double radius, double acceleration,
                                   double depth);

/// Smooth-wall flat-bottom cylinder, Mikishev and Dorozhkin:
/// delta = 4.98 sqrt(nu) R^(-3/4) g^(-1/4) (1 + (0.318 / sinh(1.84 h/R)) ((1 - h/R) / cosh(1.84
/// h/R) + 1)).
double mikishev_cylinder_decrement(double viscosity, double radius, double acceleration,
                                   double depth);

/// Smooth-wall sphere, Mikishev and Dorozhkin, B = 1e4 nu R^(-3/2) g^(-1/2) / (2 sqrt 2):
/// delta = 0.131 B^0.359 (R/h) for h/R <= 1, 0.131 B^0.359 (1 + 0.46 (2 - h/R)) / (1.46 (2 - h/R))
/// above (h the depth from the bottom of the sphere).
double mikishev_sphere_decrement(double viscosity, double radius, double acceleration,
                                 double depth);

/// Miles's ring baffle at depth d below the surface, width w, in a cylinder of radius R:
/// alpha = (w/R)(2 - w/R), delta = 2.83 exp(-4.6 d/R) alpha^(3/2), times (eta/R)^(1/2) in the
/// original form with the wave amplitude eta at the wall (eta <= 0: the amplitude-free form).
double miles_ring_baffle_decrement(double depth_below_surface, double width, double radius,
                                   double wave_amplitude = 0);

/// zeta = delta / (2 pi).
double damping_ratio_of_decrement(double delta);

} // namespace slosh::verify
