/**
 * The reports of a trade-off study: CSV, markdown and charts ({@link org.raja.tradeoff.report.TradeoffReport}), the only user of xchart.
 */
package org.raja.tradeoff.report;
