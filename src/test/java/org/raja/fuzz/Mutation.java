package org.raja.fuzz;

import java.util.List;
import org.raja.fuzz.SceneText.Kind;
import org.raja.fuzz.SceneText.Token;

/**
 * One mutation of a scene text. Every parameter is a non-negative int that the mutation reduces
 * modulo what it indexes (the length of the text, the number of numbers, of fields...), so that
 * any mutation applies to any text, and shrinking a parameter towards 0 keeps it meaningful. A
 * mutation that finds nothing to act on (no number left to replace...) returns the text unchanged.
 * The record's {@code toString} is the description printed with a failing case.
 */
sealed interface Mutation {

    /** Stray tokens inserted anywhere. */
    List<String> TOKENS = List.of("{", "}", "[", "]", "[[", "]]", "(", ")", "@", "@x", ">>", ";", ",", "=",
            "//", "\n", "\r", "\t", " ", "-", ".", "..", "e", "+1", "1e", "1.2.3", "0x10", "\u0000", "\uFEFF",
            "\u00e9", "\uD800", "\uDC00\uD800", "\u00A0", "(@", "(@a)", "@black", "@red",
            "raja.shape.Sphere", "Sphere", "raja.shape.Sphere {", "raja.shape.Sphere { }",
            "raja.Point3D { 1 ; 2 ; 3 }", "raja.Point3D { 1 ; 2 }", "raja.RGB { 1 ; 1 ; 1 }", "raja.Vector3D { 0 ; 0 ; 0 }",
            "raja.shape.Complement { texturedForm = ", "raja.shape.IsotropicVolume { 0 }",
            "raja.shape.IsotropicVolume { -1 }", "texturedForm = ", "radius = ", "radius = 0", "ns = 2147483648",
            "solids = [ ]", "priorities = [[ ]]", "priorities = [[ @a >> @a ]]", "lights = [ @x ]",
            "raja.renderer.Scene", "raja.shape.Aggregate { solids = [ ] priorities = [[ ]] }",
            "java.lang.Object { }", "raja.io.SceneReader { }", "Scene", "World", "0", "1", "-0", "NaN", "Infinity");

    /** Numbers put in place of a number of the text. */
    List<String> NUMBERS = List.of("1e308", "-1e308", "1e-308", "4.9e-324", "-0.0", "0", "NaN", "Infinity",
            "99999999999999999999999", "-2147483649", "1e999", ".5", "5.", "-.5", "1e100", "-1e100", "1.0000001e100",
            "2147483647", "2147483648", "-2147483648", "1e-320", "-", ".", "-.", "1e", "1e+", "0.0000000000000001",
            "1.7976931348623157e308", "-1", "1E2", "1e+2", "00000000000000000001",
            // in range (|x| <= 1e100), so that they reach the renderer
            "1e99", "-1e99", "1e50", "-1e50", "1e20", "1e15", "-1e15", "1e-15", "1e-50", "1e-100", "1e-300", "-1e-300",
            "1e-9", "0.5", "2", "-2", "1.5707963267948966", "1.5707963", "3.14159", "0.0001", "1000000");

    /** @return the mutated text */
    String apply(String text);

    /** Deletes up to {@code length} characters at {@code at}. */
    record DeleteRun(int at, int length) implements Mutation {
        @Override
        public String apply(String s) {
            int a = at % (s.length() + 1);
            return SceneText.replace(s, a, Math.min(s.length(), a + length), "");
        }
    }

    /** Inserts at {@code at} a copy of up to {@code length} characters taken at {@code from}. */
    record InsertCopy(int at, int from, int length) implements Mutation {
        @Override
        public String apply(String s) {
            int f = from % (s.length() + 1);
            String copy = s.substring(f, Math.min(s.length(), f + length));
            int a = at % (s.length() + 1);
            return SceneText.replace(s, a, a, copy);
        }
    }

    /** Inserts at {@code at} one of {@link #TOKENS}, {@code times} times. */
    record InsertToken(int at, int token, int times) implements Mutation {
        @Override
        public String apply(String s) {
            int a = at % (s.length() + 1);
            return SceneText.replace(s, a, a, TOKENS.get(token % TOKENS.size()).repeat(Math.max(1, times)));
        }
    }

    /** Keeps the first {@code at} characters. */
    record Truncate(int at) implements Mutation {
        @Override
        public String apply(String s) {
            return s.substring(0, at % (s.length() + 1));
        }
    }

    /**
     * Replaces {@code count} numbers from the {@code which}-th on (all of them from there for a large
     * count) by one of {@link #NUMBERS}.
     */
    record ReplaceNumbers(int which, int count, int number) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ns = SceneText.ofKind(SceneText.tokens(s), Kind.NUMBER);
            if (ns.isEmpty()) {
                return s;
            }
            String by = NUMBERS.get(number % NUMBERS.size());
            int first = which % ns.size();
            int last = (int) Math.min(ns.size(), first + (long) Math.max(1, count));
            StringBuilder b = new StringBuilder(s.length());
            int done = 0;
            for (int i = first; i < last; i++) {
                Token t = ns.get(i);
                b.append(s, done, t.start()).append(by);
                done = t.end();
            }
            return b.append(s, done, s.length()).toString();
        }
    }

    /** Replaces the {@code which}-th name or label by one of {@code length} characters (made from it). */
    record LongName(int which, int length) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ts = names(s);
            if (ts.isEmpty()) {
                return s;
            }
            Token t = ts.get(which % ts.size());
            String old = t.in(s);
            int target = Math.max(1, length) + (t.kind() == Kind.LABEL ? 1 : 0);
            StringBuilder b = new StringBuilder(target).append(old);
            while (b.length() < target) {
                b.append(b.length() % 7 == 0 ? '_' : (char) ('a' + b.length() % 26));
            }
            b.setLength(target);
            return SceneText.replace(s, t.start(), t.end(), b.toString());
        }
    }

    /**
     * A near miss of the {@code which}-th name or label: a character deleted, inserted, replaced or
     * swapped with the next, the case of a letter changed, or the package dropped or changed.
     */
    record Typo(int which, int kind, int where, int letter) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ts = names(s);
            if (ts.isEmpty()) {
                return s;
            }
            Token t = ts.get(which % ts.size());
            String old = t.in(s);
            int first = t.kind() == Kind.LABEL ? 1 : 0;
            int n = old.length() - first;
            int i = first + where % Math.max(1, n);
            char c = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.".charAt(letter % 64);
            String typo = switch (kind % 7) {
                case 0 -> n > 1 ? old.substring(0, i) + old.substring(i + 1) : old + c;
                case 1 -> old.substring(0, i) + c + old.substring(i);
                case 2 -> old.substring(0, i) + c + old.substring(Math.min(old.length(), i + 1));
                case 3 -> i + 1 < old.length()
                        ? old.substring(0, i) + old.charAt(i + 1) + old.charAt(i) + old.substring(i + 2) : old + c;
                case 4 -> {
                    char x = old.charAt(i);
                    char y = Character.isUpperCase(x) ? Character.toLowerCase(x) : Character.toUpperCase(x);
                    yield old.substring(0, i) + y + old.substring(i + 1);
                }
                case 5 -> old.lastIndexOf('.') > first ? old.substring(0, first) + old.substring(old.lastIndexOf('.') + 1)
                        : old + ".x";
                default -> old.lastIndexOf('.') > first
                        ? old.substring(0, first) + "raja.shape" + old.substring(old.lastIndexOf('.')) : "raja." + old;
            };
            return SceneText.replace(s, t.start(), t.end(), typo);
        }
    }

    /** Repeats the {@code which}-th field ({@code name = value}) right after itself. */
    record DuplicateField(int which) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ts = SceneText.tokens(s);
            List<Integer> fs = SceneText.fieldNames(s, ts);
            if (fs.isEmpty()) {
                return s;
            }
            int i = fs.get(which % fs.size());
            int end = SceneText.valueEnd(s, ts, i + 2)[0];
            return SceneText.replace(s, end, end, " " + s.substring(ts.get(i).start(), end));
        }
    }

    /**
     * Deep nesting, {@code depth} levels around the {@code which}-th value of a kind: style 0 wraps a
     * {@code texturedForm} value in Complements; 1 wraps a list in lists {@code [ [ ... ] ]}; 2 wraps
     * any value in brackets without blanks ({@code [[[[ x ]]]]}, read as graphs); 3 wraps a
     * {@code texturedForm} value in Unions of one element.
     */
    record Nest(int which, int depth, int style) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ts = SceneText.tokens(s);
            int st = style % 4;
            int start;
            int[] end;
            if (st == 1) {
                List<Integer> lists = new java.util.ArrayList<>();
                for (int i = 0; i < ts.size(); i++) {
                    if (ts.get(i).in(s).equals("[")) {
                        lists.add(i);
                    }
                }
                if (lists.isEmpty()) {
                    return s;
                }
                int i = lists.get(which % lists.size());
                start = ts.get(i).start();
                end = SceneText.valueEnd(s, ts, i);
            } else {
                List<Integer> fs = SceneText.fieldNames(s, ts);
                List<Integer> chosen = new java.util.ArrayList<>();
                for (int f : fs) {
                    if (st == 2 || ts.get(f).in(s).equals("texturedForm")) {
                        chosen.add(f);
                    }
                }
                if (chosen.isEmpty() || chosen.get(which % chosen.size()) + 2 >= ts.size()) {
                    return s;
                }
                int i = chosen.get(which % chosen.size()) + 2;
                start = ts.get(i).start();
                end = SceneText.valueEnd(s, ts, i);
            }
            String open = switch (st) {
                case 0 -> "raja.shape.Complement { texturedForm = ";
                case 1 -> "[ ";
                case 2 -> "[";
                default -> "raja.shape.Union { texturedForms = [ ";
            };
            String close = switch (st) {
                case 0 -> " }";
                case 1 -> " ]";
                case 2 -> "]";
                default -> " ] }";
            };
            StringBuilder b = new StringBuilder(s.length() + depth * (open.length() + close.length()));
            b.append(s, 0, start);
            b.append(open.repeat(depth));
            b.append(s, start, end[0]);
            b.append(close.repeat(depth));
            b.append(s, end[0], s.length());
            return b.toString();
        }
    }

    /** Swaps the {@code first}-th and {@code second}-th labels (definitions or references). */
    record SwapLabels(int first, int second) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ls = SceneText.ofKind(SceneText.tokens(s), Kind.LABEL);
            if (ls.size() < 2) {
                return s;
            }
            int i = first % ls.size();
            int j = second % ls.size();
            if (i == j) {
                j = (j + 1) % ls.size();
            }
            Token a = ls.get(Math.min(i, j));
            Token b = ls.get(Math.max(i, j));
            return s.substring(0, a.start()) + b.in(s) + s.substring(a.end(), b.start()) + a.in(s) + s.substring(b.end());
        }
    }

    /** Deletes the {@code which}-th label definition {@code (@name)}. */
    record RemoveLabelDefinition(int which) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ts = SceneText.tokens(s);
            List<Integer> ds = SceneText.labelDefinitions(s, ts);
            if (ds.isEmpty()) {
                return s;
            }
            int i = ds.get(which % ds.size());
            return SceneText.replace(s, ts.get(i).start(), ts.get(i + 2).end(), "");
        }
    }

    /**
     * Replaces the value of the {@code which}-th field by the value of a field of the same name in
     * a seed scene (the {@code donor}-th, at its {@code from}-th such field), the label definitions
     * of the grafted value removed so that they do not clash: a structure-aware crossover that
     * mostly keeps the types right, so that new scenes reach the renderer.
     */
    record Graft(int which, int donor, int from) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ts = SceneText.tokens(s);
            List<Integer> fs = SceneText.fieldNames(s, ts);
            if (fs.isEmpty()) {
                return s;
            }
            int i = fs.get(which % fs.size());
            String name = ts.get(i).in(s);
            List<FuzzSeeds.Seed> seeds = FuzzSeeds.all();
            String d = seeds.get(donor % seeds.size()).text();
            List<Token> dts = SceneText.tokens(d);
            List<Integer> same = new java.util.ArrayList<>();
            for (int f : SceneText.fieldNames(d, dts)) {
                if (dts.get(f).in(d).equals(name)) {
                    same.add(f);
                }
            }
            if (same.isEmpty() || i + 2 >= ts.size()) {
                return s;
            }
            int f = same.get(from % same.size());
            if (f + 2 >= dts.size()) {
                return s;
            }
            int dStart = dts.get(f + 2).start();
            String value = d.substring(dStart, SceneText.valueEnd(d, dts, f + 2)[0])
                    .replaceAll("\\(\\s*@[A-Za-z0-9_.]+\\s*\\)", "");
            int start = ts.get(i + 2).start();
            int end = SceneText.valueEnd(s, ts, i + 2)[0];
            return SceneText.replace(s, start, end, value);
        }
    }

    /**
     * Adds the priority {@code @a >> @b} to the {@code which}-th priority graph, a and b being the
     * {@code a}-th and {@code b}-th labels defined in the text.
     */
    record AddPriority(int which, int a, int b) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ts = SceneText.tokens(s);
            List<Integer> graphs = new java.util.ArrayList<>();
            for (int i = 0; i < ts.size(); i++) {
                if (ts.get(i).in(s).equals("[[")) {
                    graphs.add(i);
                }
            }
            List<Integer> ds = SceneText.labelDefinitions(s, ts);
            if (graphs.isEmpty() || ds.isEmpty()) {
                return s;
            }
            int g = graphs.get(which % graphs.size());
            String la = ts.get(ds.get(a % ds.size()) + 1).in(s);
            String lb = ts.get(ds.get(b % ds.size()) + 1).in(s);
            boolean empty = g + 1 < ts.size() && ts.get(g + 1).in(s).equals("]]");
            int at = ts.get(g).end();
            return SceneText.replace(s, at, at, " " + la + " >> " + lb + (empty ? " " : ", "));
        }
    }

    /**
     * Shares a sub-form: the {@code which}-th {@code texturedForm} value V becomes, over {@code levels}
     * levels, {@code C (@sN) { texturedForms = [ C (@sN-1) { ... }, @sN-1 ] }} with C a Union (style
     * even) or an Intersection (odd), level 0 being {@code C (@s0) { texturedForms = [ V ] }}: the same
     * shape (X op X = X), written in O(levels) but standing for a tree of 2^levels copies of V.
     */
    record Share(int which, int levels, int style) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ts = SceneText.tokens(s);
            List<Integer> fs = new java.util.ArrayList<>();
            for (int f : SceneText.fieldNames(s, ts)) {
                if (ts.get(f).in(s).equals("texturedForm") && f + 2 < ts.size()) {
                    fs.add(f);
                }
            }
            if (fs.isEmpty()) {
                return s;
            }
            int f = fs.get(which % fs.size());
            int start = ts.get(f + 2).start();
            int end = SceneText.valueEnd(s, ts, f + 2)[0];
            String c = style % 2 == 0 ? "raja.shape.Union" : "raja.shape.Intersection";
            String label = "@share" + which + "_";
            String form = c + " (" + label + "0) { texturedForms = [ " + s.substring(start, end) + " ] }";
            for (int i = 1; i <= levels; i++) {
                form = c + " (" + label + i + ") { texturedForms = [ " + form + ", " + label + (i - 1) + " ] }";
            }
            return SceneText.replace(s, start, end, form);
        }
    }

    /**
     * A deep chain through labels: the {@code which}-th {@code texturedForm} value V (style 0 to
     * 2) or {@code solid} value (style 3) becomes {@code @L0}, and {@code C (@L0) { f = @L1 }},
     * ..., {@code C (@Ln-1) { f = V }} are defined flat, in an ignored {@code textureIn} inserted
     * before the first {@code texture} field (labels defined in an ignored field are defined), C
     * being a Complement (style 0), a one-member Union (1) or Intersection (2), or a one-member
     * Aggregate (3): a scene graph {@code length} deeper from a file nested no deeper. Each link
     * refers to one defined after it, so that binding follows the chain down.
     */
    record LabelChain(int which, int length, int style) implements Mutation {
        @Override
        public String apply(String s) {
            int st = style % 4;
            String field = st == 3 ? "solid" : "texturedForm";
            List<Token> ts = SceneText.tokens(s);
            List<Integer> fs = new java.util.ArrayList<>();
            for (int f : SceneText.fieldNames(s, ts)) {
                if (ts.get(f).in(s).equals(field) && f + 2 < ts.size()) {
                    fs.add(f);
                }
            }
            if (fs.isEmpty() || length < 1) {
                return s;
            }
            int f = fs.get(which % fs.size());
            int start = ts.get(f + 2).start();
            int end = SceneText.valueEnd(s, ts, f + 2)[0];
            String value = s.substring(start, end);
            String label = "@chain" + which + "s" + st + "_";
            String open = switch (st) {
                case 0 -> "raja.shape.Complement (#) { texturedForm = ";
                case 1 -> "raja.shape.Union (#) { texturedForms = [ ";
                case 2 -> "raja.shape.Intersection (#) { texturedForms = [ ";
                default -> "raja.shape.Aggregate (#) { solids = [ ";
            };
            String close = st == 0 ? " }" : " ] }";
            StringBuilder chain = new StringBuilder("textureIn = [ ");
            for (int i = 0; i < length; i++) {
                chain.append(i == 0 ? "" : ", ").append(open.replace("#", label + i))
                        .append(i + 1 < length ? label + (i + 1) : value).append(close);
            }
            chain.append(" ] ");
            String t = SceneText.replace(s, start, end, label + "0");
            List<Token> tt = SceneText.tokens(t);
            for (int g : SceneText.fieldNames(t, tt)) {
                if (tt.get(g).in(t).equals("texture")) {
                    int at = tt.get(g).start();
                    return SceneText.replace(t, at, at, chain.toString());
                }
            }
            return s;
        }
    }

    /**
     * Many solids sharing one form (a file of 50,000 such solids once took minutes): the {@code which}-th
     * {@code form} value gets a label (its own, if it has one), and {@code count} solids of that
     * form are added at the start of the first {@code solids} list: opaque (style even) or glass
     * (odd, so that their overlaps reach the priority rules).
     */
    record ShareForm(int which, int count, int style) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ts = SceneText.tokens(s);
            List<Integer> forms = new java.util.ArrayList<>();
            int solids = -1;
            for (int f : SceneText.fieldNames(s, ts)) {
                String name = ts.get(f).in(s);
                if (name.equals("form") && f + 2 < ts.size()) {
                    forms.add(f);
                } else if (name.equals("solids") && solids < 0 && f + 2 < ts.size() && ts.get(f + 2).in(s).equals("[")) {
                    solids = f + 2;
                }
            }
            if (forms.isEmpty() || solids < 0 || count < 1) {
                return s;
            }
            int v = forms.get(which % forms.size()) + 2;
            String label;
            String labelled = s;
            int shift = 0;
            if (ts.get(v).kind() == Kind.LABEL) {
                label = ts.get(v).in(s);
            } else if (v + 2 < ts.size() && ts.get(v + 1).in(s).equals("(") && ts.get(v + 2).kind() == Kind.LABEL) {
                label = ts.get(v + 2).in(s);
            } else if (ts.get(v).kind() == Kind.NAME) {
                label = "@shared" + which;
                String def = " (" + label + ")";
                labelled = SceneText.replace(s, ts.get(v).end(), ts.get(v).end(), def);
                shift = ts.get(v).end() <= ts.get(solids).end() ? def.length() : 0;
            } else {
                return s;
            }
            String texture = style % 2 == 0 ? "raja.shape.LocalTexture { kd = 0.5 }"
                    : "raja.shape.LocalTexture { kd = 0.1 ktg = 0.8 }";
            String volume = style % 2 == 0 ? "" : " volume = raja.shape.IsotropicVolume { 1.5 }";
            String one = "raja.shape.BasicSolid { texturedForm = raja.shape.BasicTexturedForm { form = " + label
                    + " texture = raja.shape.PlainTexture { localTexture = " + texture + " } }" + volume + " }";
            boolean empty = solids + 1 < ts.size() && ts.get(solids + 1).in(s).equals("]");
            StringBuilder b = new StringBuilder(" ");
            for (int i = 0; i < count; i++) {
                b.append(i == 0 ? "" : ", ").append(one);
            }
            b.append(empty ? "" : ",");
            int at = ts.get(solids).end() + shift;
            return SceneText.replace(labelled, at, at, b.toString());
        }
    }

    /** Values at and beyond the bound of colours ({@code RGB.MAX_COMPONENT}, 1e6). */
    List<String> COLOURS = List.of("1e6", "1000000", "999999.9999", "1000000.0000001", "1e7", "5e5", "1e20",
            "3.4028235e38", "1e50", "1e100");

    /**
     * A huge colour: in the {@code which}-th {@code RGB { r ; g ; b }} body, one component (style
     * 0 to 2) or every one (3) becomes one of {@link #COLOURS}; style 4 replaces the number of
     * the {@code which}-th colour field that takes a grey ({@code kd}, {@code krl}, {@code krg},
     * {@code ktl}, {@code ktg}, {@code kr}, {@code kt}, {@code kdUn}, {@code kdDeux}).
     */
    record HugeColour(int which, int value, int style) implements Mutation {
        private static final java.util.Set<String> GREY_FIELDS = java.util.Set.of("kd", "krl", "krg", "ktl", "ktg",
                "kr", "kt", "kdUn", "kdDeux");

        @Override
        public String apply(String s) {
            String by = COLOURS.get(value % COLOURS.size());
            List<Token> ts = SceneText.tokens(s);
            int st = style % 5;
            if (st == 4) {
                List<Token> greys = new java.util.ArrayList<>();
                for (int f : SceneText.fieldNames(s, ts)) {
                    if (GREY_FIELDS.contains(ts.get(f).in(s)) && f + 2 < ts.size()
                            && ts.get(f + 2).kind() == Kind.NUMBER) {
                        greys.add(ts.get(f + 2));
                    }
                }
                if (greys.isEmpty()) {
                    return s;
                }
                Token t = greys.get(which % greys.size());
                return SceneText.replace(s, t.start(), t.end(), by.split(" ")[0]);
            }
            List<List<Token>> bodies = new java.util.ArrayList<>();
            for (int i = 0; i + 1 < ts.size(); i++) {
                String x = ts.get(i).in(s);
                if (!x.equals("raja.RGB") && !x.equals("RGB")) {
                    continue;
                }
                int j = i + 1;
                if (j + 2 < ts.size() && ts.get(j).in(s).equals("(")) {
                    j += 3;
                }
                if (j < ts.size() && ts.get(j).in(s).equals("{")) {
                    List<Token> numbers = new java.util.ArrayList<>();
                    for (int k = j + 1; k < ts.size() && !ts.get(k).in(s).equals("}"); k++) {
                        if (ts.get(k).kind() == Kind.NUMBER) {
                            numbers.add(ts.get(k));
                        }
                    }
                    if (!numbers.isEmpty()) {
                        bodies.add(numbers);
                    }
                }
            }
            if (bodies.isEmpty()) {
                return s;
            }
            List<Token> body = bodies.get(which % bodies.size());
            if (st == 3) {
                Token first = body.get(0);
                Token last = body.get(body.size() - 1);
                String v = by.split(" ")[0];
                return SceneText.replace(s, first.start(), last.end(), v + " ; " + v + " ; " + v);
            }
            Token t = body.get(st % body.size());
            return SceneText.replace(s, t.start(), t.end(), by.split(" ")[0]);
        }
    }

    private static List<Token> names(String s) {
        List<Token> out = new java.util.ArrayList<>();
        for (Token t : SceneText.tokens(s)) {
            if (t.kind() == Kind.NAME || t.kind() == Kind.LABEL) {
                out.add(t);
            }
        }
        return out;
    }

    /**
     * Aggregates nested {@code levels} deep around the {@code which}-th {@code solid} value V,
     * each level is
     * {@code Aggregate { solids = [ inner, ball ] priorities = [[ inner >> ball ]] }} with a
     * small ball, the priority given (style even) or left out (odd, so that an overlap is an
     * unknown priority). Before the memo kept member hits, each level asked its inner
     * aggregate twice per ray: 2^levels.
     */
    record NestAggregates(int which, int levels, int style) implements Mutation {
        @Override
        public String apply(String s) {
            List<Token> ts = SceneText.tokens(s);
            List<Integer> fs = new java.util.ArrayList<>();
            for (int f : SceneText.fieldNames(s, ts)) {
                if (ts.get(f).in(s).equals("solid") && f + 2 < ts.size()) {
                    fs.add(f);
                }
            }
            if (fs.isEmpty() || levels < 1) {
                return s;
            }
            int f = fs.get(which % fs.size());
            int start = ts.get(f + 2).start();
            int end = SceneText.valueEnd(s, ts, f + 2)[0];
            String inner = "raja.shape.Aggregate (@nest" + which + "_0) { solids = [ " + s.substring(start, end) + " ] }";
            for (int k = 1; k <= levels; k++) {
                String ball = "raja.shape.BasicSolid (@nestball" + which + "_" + k + ") { texturedForm ="
                        + " raja.shape.BasicTexturedForm { form = raja.shape.Sphere { center = raja.Point3D { 0.1 ; 0 ; 0 }"
                        + " radius = 0.3 } texture = raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture {"
                        + " kd = 0.5 } } } }";
                String edge = style % 2 == 0 ? " priorities = [[ @nest" + which + "_" + (k - 1) + " >> @nestball" + which
                        + "_" + k + " ]]" : "";
                inner = "raja.shape.Aggregate (@nest" + which + "_" + k + ") { solids = [ " + inner + ", " + ball + " ]"
                        + edge + " }";
            }
            return SceneText.replace(s, start, end, inner);
        }
    }
}
