/**
 * What {@code raja check} tells of a scene without rendering it: copies of a form, overlaps
 * without a priority, cycles of priorities and contacts, one class per check ({@link org.raja.check.SceneCheck}).
 */
package org.raja.check;
