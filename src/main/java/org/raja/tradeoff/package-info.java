/**
 * The speed-for-accuracy study behind {@code raja tradeoff}: its settings and sweeps, the study
 * ({@link org.raja.tradeoff.TradeoffStudy}) and the cost guards of references and exact renders.
 */
package org.raja.tradeoff;
