/**
 * The speed-for-accuracy study behind {@code raja tradeoff}: its settings and sweeps, the study
 * ({@link org.raja.tradeoff.TradeoffStudy}) and the cost guard of its references.
 */
package org.raja.tradeoff;
