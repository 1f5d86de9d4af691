#pragma once
// Configuration (view) factors between finite areas in closed form, from J. R. Howell's
// "A Catalog of Radiation Heat Transfer Configuration Factors" (3rd ed., thermalradiation.net,
// section C; the same formulas are in Incropera & DeWitt, Fundamentals of Heat and Mass
// Transfer, Table 13.2). F_12 is the fraction of the flux leaving a Lambertian (diffuse)
// surface 1 that arrives at surface 2; a uniform Lambertian surface 1 of radiance L sends
// Phi_12 = pi L A_1 F_12 to surface 2 (reciprocity: A_1 F_12 = A_2 F_21).
//
// These are the independent references the flux integrators (radiometry/flux.h) are tested
// against, and the closed forms `spectrad radiometry flux` uses where a geometry matches.
namespace spectrad::config_factors {

/// C-41, coaxial parallel disks of radii r1 (from) and r2 (to) a distance h apart:
/// R_i = r_i / h, X = 1 + (1 + R_2^2) / R_1^2, F_12 = (X - sqrt(X^2 - 4 (R_2 / R_1)^2)) / 2.
double coaxial_disks(double r1, double r2, double h);

/// C-11, identical directly opposed parallel rectangles a x b a distance c apart:
/// X = a / c, Y = b / c,
/// F_12 = 2 / (pi X Y) { ln sqrt[(1 + X^2)(1 + Y^2) / (1 + X^2 + Y^2)]
///        + X sqrt(1 + Y^2) atan(X / sqrt(1 + Y^2)) + Y sqrt(1 + X^2) atan(Y / sqrt(1 + X^2))
///        - X atan X - Y atan Y }.
double opposed_rectangles(double a, double b, double c);

/// C-14, perpendicular rectangles with a common edge of length l: surface 1 of width w and
/// surface 2 of height h (both measured away from the common edge). W = w / l, H = h / l,
/// F_12 = 1 / (pi W) { W atan(1/W) + H atan(1/H) - sqrt(H^2 + W^2) atan(1 / sqrt(H^2 + W^2))
///        + (1/4) ln( [(1 + W^2)(1 + H^2) / (1 + W^2 + H^2)]
///                    [W^2 (1 + W^2 + H^2) / ((1 + W^2)(W^2 + H^2))]^(W^2)
///                    [H^2 (1 + H^2 + W^2) / ((1 + H^2)(H^2 + W^2))]^(H^2) ) }.
double perpendicular_rectangles(double l, double w, double h);

/// Sphere of radius R to a coaxial disk of radius r whose plane is a distance h from the
/// sphere's centre (h >= R): F = (1/2) (1 - 1 / sqrt(1 + (r / h)^2)), independent of R (Rohsenow
/// et al., Handbook of Heat Transfer, 3rd ed., p. 7.84, which tabulates F = 0.2764 for r = 1,
/// h = 0.5): the disk's solid angle from the centre over 4 pi.
double sphere_to_coaxial_disk(double h, double r);

}  // namespace spectrad::config_factors
