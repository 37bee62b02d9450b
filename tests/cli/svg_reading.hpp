#pragma once
// Reading back the SVG `versor plot` writes: its elements in order with
// their attributes, and the object and panel groups each one lies in.
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace versor::test {

struct SvgElement {
    std::string tag;  ///< "polyline", "line", "rect", "text", "circle", "g"
    std::map<std::string, std::string> attributes;
    std::string text;    ///< of a <text>, as written (escaped)
    std::string object;  ///< data-name of the enclosing object group, as written (escaped)
    std::map<std::string, std::string> panel;  ///< the enclosing panel group's attributes
    std::map<std::string, std::string> box;    ///< the attributes of the panel's plot-box

    std::string operator[](const std::string& name) const {
        const auto it = attributes.find(name);
        return it == attributes.end() ? "" : it->second;
    }
    double number(const std::string& name) const { return std::stod((*this)[name]); }
    bool hasClass(const std::string& cls) const {
        const std::string all = " " + (*this)["class"] + " ";
        return all.find(" " + cls + " ") != std::string::npos;
    }
};

inline std::map<std::string, std::string> attributesOf(const std::string& tagText) {
    std::map<std::string, std::string> out;
    static const std::regex attribute(R"re(([A-Za-z_:][-A-Za-z0-9_:.]*)="([^"]*)")re");
    for (std::sregex_iterator it(tagText.begin(), tagText.end(), attribute), end; it != end; ++it) out[(*it)[1]] = (*it)[2];
    return out;
}

/// Every element of the document but the <svg> root, in order. Group
/// openings come as "g"; closings update the context only.
inline std::vector<SvgElement> readSvg(const std::string& svg) {
    std::vector<SvgElement> out;
    static const std::regex tag(R"re(<(/?)([a-z]+)([^>]*?)(/?)>)re");
    std::vector<std::map<std::string, std::string>> groups;
    std::string object;
    std::map<std::string, std::string> panel, box;
    for (std::sregex_iterator it(svg.begin(), svg.end(), tag), end; it != end; ++it) {
        const std::smatch& m = *it;
        const std::string name = m[2];
        if (name == "svg" || name == "title") continue;
        if (m[1] == "/") {
            if (name == "g" && !groups.empty()) {
                const auto closing = groups.back();
                groups.pop_back();
                if (closing.count("class") && closing.at("class") == "panel") panel.clear(), box.clear();
                if (closing.count("class") && closing.at("class") == "object") object.clear();
            }
            continue;
        }
        SvgElement e;
        e.tag = name;
        e.attributes = attributesOf(m[3]);
        if (name == "text") {
            const auto close = svg.find("</text>", std::size_t(m.position(0) + m.length(0)));
            e.text = svg.substr(std::size_t(m.position(0) + m.length(0)), close - std::size_t(m.position(0) + m.length(0)));
        }
        if (name == "g") {
            groups.push_back(e.attributes);
            if (e["class"] == "object") object = e["data-name"];
            if (e["class"] == "panel") panel = e.attributes;
        }
        if (name == "rect" && e["class"] == "plot-box") box = e.attributes;
        e.object = object;
        e.panel = panel;
        e.box = box;
        out.push_back(std::move(e));
    }
    return out;
}

/// The points of a polyline's "points" attribute.
inline std::vector<std::pair<double, double>> pointsOf(const SvgElement& polyline) {
    std::vector<std::pair<double, double>> out;
    static const std::regex point(R"re((-?[0-9.]+),(-?[0-9.]+))re");
    const std::string text = polyline["points"];
    for (std::sregex_iterator it(text.begin(), text.end(), point), end; it != end; ++it)
        out.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
    return out;
}

}  // namespace versor::test
