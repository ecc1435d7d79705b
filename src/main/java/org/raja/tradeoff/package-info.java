/**
 * The speed-for-accuracy study behind {@code raja tradeoff} and docs/tradeoff.md:
 * {@link org.raja.tradeoff.TradeoffStudy} renders a reference of each scene (its cost kept
 * within a budget by {@link org.raja.tradeoff.ReferenceGuard}), times a sweep of settings
 * against it and writes a CSV, a markdown table and a chart; {@link org.raja.renderer.CostGuard}
 * estimates the cost of any render before it starts. The chart needs the optional
 * {@code org.knowm.xchart:xchart} dependency. Invalid input is an
 * {@link java.lang.IllegalArgumentException} with a message for the user.
 */
package org.raja.tradeoff;
