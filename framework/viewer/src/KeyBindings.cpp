#include <dec/viewer/KeyBindings.h>

#include <algorithm>
#include <cctype>

namespace dec::viewer {

std::optional<KeyChord> KeyBindings::chordForCharacter(char c)
{
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isupper(u)) return KeyChord{c, true};
    if (std::islower(u)) return KeyChord{std::toupper(u), false};
    if (std::isdigit(u)) return KeyChord{c, false};
    // Unshifted punctuation has GLFW codes equal to its ASCII code.
    static const std::string plain = " '-,./;=[\\]`";
    if (plain.find(c) != std::string::npos) return KeyChord{c, false};
    return std::nullopt;
}

void KeyBindings::add(char key, const std::string& description, std::function<void()> action)
{
    const std::optional<KeyChord> chord = chordForCharacter(key);
    if (!chord) return;
    std::string label = key == ' ' ? "space" : std::string(1, key);
    if (chord->shift) label = "shift+" + std::string(1, static_cast<char>(std::tolower(static_cast<unsigned char>(key))));
    add(*chord, label, description, std::move(action));
}

void KeyBindings::add(KeyChord chord, const std::string& label, const std::string& description,
                      std::function<void()> action, bool listed)
{
    // A later binding of the same chord replaces the earlier one.
    bindings_.erase(std::remove_if(bindings_.begin(), bindings_.end(), [&](const KeyBinding& b) { return b.chord == chord; }),
                    bindings_.end());
    bindings_.push_back({chord, label, description, std::move(action), listed});
}

bool KeyBindings::trigger(KeyChord chord) const
{
    for (const KeyBinding& b : bindings_) {
        if (b.chord == chord) {
            // Copy first: the action may rebind keys and so invalidate `b`.
            const std::function<void()> action = b.action;
            action();
            return true;
        }
    }
    return false;
}

bool KeyBindings::isBound(KeyChord chord) const
{
    return std::any_of(bindings_.begin(), bindings_.end(), [&](const KeyBinding& b) { return b.chord == chord; });
}

std::string KeyBindings::helpText() const
{
    std::size_t width = 0;
    for (const KeyBinding& b : bindings_)
        if (b.listed) width = std::max(width, b.label.size());
    std::string text;
    for (const KeyBinding& b : bindings_) {
        if (!b.listed) continue;
        text += "  " + b.label + std::string(width + 2 - b.label.size(), ' ') + b.description + '\n';
    }
    return text;
}

}  // namespace dec::viewer
