package org.raja.check;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.raja.form.ShapeDepth;
import org.raja.scene.Scene;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.SceneGraph;
import org.raja.solid.Solid;
import org.raja.texturedform.BasicTexturedForm;

/**
 * What can be told of a scene without rendering it, for {@code raja check}: the depth of its
 * graph and the findings of each check ({@link CopyCheck}, {@link OverlapCheck},
 * {@link CycleCheck}, {@link ContactCheck}), from one walk of the graph ({@link SceneGraph}).
 * Linear in the graph, bounded where pairs of solids are compared ({@link #MAX_PAIRS}).
 */
public final class SceneCheck {
    /** The most pairs of members of one aggregate compared, so that the check stays fast. */
    public static final long MAX_PAIRS = 4_000_000;
    /** The most overlaps listed per aggregate. */
    public static final int MAX_OVERLAPS = 10;
    /** The points per axis of the grid on which a pair of solids is searched for a common point. */
    public static final int GRID = 16;
    /** The most pairs of one aggregate searched on the grid. */
    public static final int MAX_SEARCHED_PAIRS = 1000;

    private final int depth;
    private final List<Copies> copies;
    private final OverlapCheck overlaps = new OverlapCheck();
    private final ContactCheck contacts = new ContactCheck();
    private final List<Cycle> cycles = new ArrayList<>();

    private SceneCheck(Solid top) {
        depth = top.depth();
        CopyCheck copyCheck = new CopyCheck();
        List<Aggregate> aggregates = new ArrayList<>();
        SceneGraph.walk(top, new SceneGraph.Visitor() {
            @Override
            public boolean aggregate(Aggregate aggregate) {
                aggregates.add(aggregate);
                return true;
            }

            @Override
            public boolean leaf(BasicTexturedForm leaf, BasicSolid in) {
                copyCheck.add(leaf.getForm(), in);
                return true;
            }
        });
        for (Aggregate g : aggregates) {
            overlaps.add(g);
            cycles.addAll(CycleCheck.of(g));
            contacts.add(g);
        }
        copies = copyCheck.copies();
    }

    /**
     * @param scene a scene
     * @return what can be told of it without rendering
     */
    public static SceneCheck of(Scene scene) {
        return new SceneCheck(scene.getWorld().getSolid());
    }

    /** @return the depth of the scene's graph ({@link Solid#depth()} of the world's solid) */
    public int getDepth() {
        return depth;
    }

    /** @return the limit on that depth, {@link ShapeDepth#MAX} */
    public int getMaxDepth() {
        return ShapeDepth.MAX;
    }

    /** @return the forms written more than once, in the order first met */
    public List<Copies> getCopies() {
        return Collections.unmodifiableList(copies);
    }

    /** @return members of aggregates that overlap without a priority (at most {@link #MAX_OVERLAPS} per aggregate) */
    public List<Overlap> getOverlaps() {
        return Collections.unmodifiableList(overlaps.overlaps());
    }

    /** @return whether an aggregate has more overlaps than the {@link #MAX_OVERLAPS} listed */
    public boolean hasMoreOverlaps() {
        return overlaps.hasMore();
    }

    /**
     * @return whether the search for overlaps stopped early in an aggregate (more than
     *         {@link #MAX_PAIRS} pairs of members to compare, or {@link #MAX_SEARCHED_PAIRS} to
     *         search on the grid): then some overlaps may not be listed
     */
    public boolean isSearchIncomplete() {
        return overlaps.isIncomplete();
    }

    /** @return the cycles of priorities */
    public List<Cycle> getCycles() {
        return Collections.unmodifiableList(cycles);
    }

    /** @return the pairs of solids that touch along a surface, in the order found */
    public List<Contact> getContacts() {
        return contacts.contacts();
    }

    /** @return whether the search for contacts stopped early in some aggregate */
    public boolean isContactSearchIncomplete() {
        return contacts.isIncomplete();
    }
}
