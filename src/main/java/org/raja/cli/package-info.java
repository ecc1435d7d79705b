/**
 * The {@code raja} command line, built on picocli: {@code raja render} renders a scene file
 * to a PNG, {@code raja check} validates one. The library never imports this package; its
 * dependencies (picocli, progressbar) are optional dependencies of the library artifact and
 * are shaded into the executable jar (classifier {@code cli}).
 *
 * <p>Exit codes: 0 success; 2 usage error or bad scene; 1 failure while rendering or
 * writing. User errors print one line ({@code FILE:LINE:COL: message} for scene files) and
 * no stack trace unless {@code --debug} is given.
 */
package org.raja.cli;
