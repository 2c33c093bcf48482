#pragma once
// What each key does, with the one-line descriptions the help overlay and the terminal show.
// Keys are named by the character they type ('s', 'S' = shift+s, '[', '3'); a few special keys
// have names of their own (Key::Left ...). Codes are GLFW's.

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace dec::viewer {

namespace Key {
constexpr int Space = 32, Escape = 256, Enter = 257, Tab = 258, Right = 262, Left = 263, Down = 264, Up = 265,
              PageUp = 266, PageDown = 267, F1 = 290;
}

struct KeyChord {
    int key = 0;       // GLFW key code
    bool shift = false;
    bool operator==(const KeyChord& o) const { return key == o.key && shift == o.shift; }
};

struct KeyBinding {
    KeyChord chord;
    std::string label;        // how the help names the key ("s", "shift+s", "left")
    std::string description;  // what it does, in a few words
    std::function<void()> action;
    bool listed = true;       // false for aliases that the help leaves out
};

class KeyBindings {
public:
    // Binds a printable character; an uppercase letter means shift + that letter.
    void add(char key, const std::string& description, std::function<void()> action);
    // Binds a key code with an explicit help label.
    void add(KeyChord chord, const std::string& label, const std::string& description, std::function<void()> action,
             bool listed = true);

    // Runs the action bound to the chord; false when nothing is bound.
    bool trigger(KeyChord chord) const;
    bool isBound(KeyChord chord) const;

    void clear() { bindings_.clear(); }
    const std::vector<KeyBinding>& all() const { return bindings_; }

    // "  label   description" lines for the listed bindings.
    std::string helpText() const;

    // The chord a typed character stands for (US layout), or nothing for characters without a key.
    static std::optional<KeyChord> chordForCharacter(char c);

private:
    std::vector<KeyBinding> bindings_;
};

}  // namespace dec::viewer
