package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class NodeEqualityTest {

    @Test
    void comparesKindsAndContent() {
        assertTrue(NodeEquality.equal(TestSupport.parse("[ 1, @a ]"), TestSupport.parse("[1,@a]")));
        assertFalse(NodeEquality.equal(TestSupport.parse("[ 1 ]"), TestSupport.parse("[ 1.0 ]")));
        assertFalse(NodeEquality.equal(TestSupport.parse("[ ]"), TestSupport.parse("[[ ]]")));
        assertFalse(NodeEquality.equal(TestSupport.parse("[ @a ]"), TestSupport.parse("[ A { } ]")));
        assertFalse(NodeEquality.equal(NumberNode.of(1L), null));
    }

    @Test
    void shallowHashesAgreeWithEquality() {
        SceneNode a = TestSupport.parse("A { b = [ 1, C { d = 2 } ] }");
        SceneNode b = SceneParser.parse("\n\nA{b=[1,C{d=2}]}", "x");
        assertEquals(NodeEquality.hash(a), NodeEquality.hash(b));
        assertEquals(NodeEquality.shallowHash(a), NodeEquality.shallowHash(b));
        // differences deep inside are allowed to collide, shallow ones are seen
        assertEquals(NodeEquality.hash(a), NodeEquality.hash(TestSupport.parse("A { b = [ 1, C { d = 3 } ] }")));
        assertFalse(NodeEquality.hash(a) == NodeEquality.hash(TestSupport.parse("A { c = [ 1, C { d = 2 } ] }")));
        assertEquals(new ListNode(List.of()).hashCode(), NodeEquality.hash(new ListNode(List.of())));
    }
}
