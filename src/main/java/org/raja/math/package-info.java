/**
 * Root finders of general use: {@link org.raja.math.Quadratic} (the two real roots of a
 * quadratic, computed without cancellation) and {@link org.raja.math.QuarticSolver} (the
 * real roots of a monic quartic, by a closed form polished by Newton, or by Sturm
 * sequences). They know nothing of rays or forms; forms call them.
 */
package org.raja.math;
